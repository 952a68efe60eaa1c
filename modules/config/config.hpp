// The validating reader of config/picopilot.yaml. A section reader is one small function per
// module, found by overload (argument-dependent lookup) from the section's parameter type:
//
//   void read_section(config::Node& n, SafetyParams& p) {
//     n.number("max_speed", p.max_speed, 0.0, 0.5);  // key, member (its default), range
//   }
//   root.section("safety", params.safety);
//
// Every key in the file must be read by some section; a missing key, an unknown key, a wrong type
// or a value out of range is an Error naming the file, line, key and the allowed values.
// The first error wins; after it, getters return their lower bound or fallback and record nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/result.hpp"

namespace pp::config {

struct State;

// A tuning parameter as its section declared it: read with a getter that takes the member itself
// (number(key, member, lo, hi) and the like), so its key, range and compiled default are stated in
// one place, the section reader. Tests compare these with the shipped file and its comments.
struct Declaration {
  enum class Kind : uint8_t { number, integer, boolean };
  std::string key;  // full path, "safety.max_brake"
  Kind kind = Kind::number;
  double lo = 0.0;  // range (booleans: 0..1)
  double hi = 0.0;
  double compiled = 0.0;         // the member's value before reading: the code's default
  double value = 0.0;            // the file's
  int line = 0;                  // 1-based line of the key in the file
  const void* member = nullptr;  // where it was read into, and its size in bytes
  std::size_t size = 0;
  // The member's offset in the configuration object read_file/read_text filled; -1 when it lies
  // elsewhere (a list's element).
  std::ptrdiff_t offset = -1;
};

class Node {
 public:
  // Required keys.
  double number(const std::string& key, double lo, double hi);
  int64_t integer(const std::string& key, int64_t lo, int64_t hi);
  bool boolean(const std::string& key);
  std::string text(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed);
  // A list of numbers with min_count..max_count entries, each in [lo, hi].
  std::vector<double> numbers(const std::string& key, double lo, double hi, std::size_t min_count,
                              std::size_t max_count);
  // A list of strings (e.g. thread names) with min_count..max_count entries.
  std::vector<std::string> texts(const std::string& key, std::size_t min_count, std::size_t max_count);

  // Required keys read into a member: the member's value is the compiled default (recorded as a
  // Declaration), the file's value replaces it. On error the member keeps its value.
  void number(const std::string& key, double& member, double lo, double hi);
  void boolean(const std::string& key, bool& member);
  template <typename I>
  void integer(const std::string& key, I& member, int64_t lo, int64_t hi) {
    static_assert(std::is_integral_v<I> && sizeof(I) <= sizeof(int64_t));
    int64_t v = static_cast<int64_t>(member);
    declare_integer(key, v, lo, hi, &member, sizeof(I));
    member = static_cast<I>(v);
  }

  // Optional keys: the fallback when the key is absent; a present key is validated as above.
  double number_or(const std::string& key, double fallback, double lo, double hi);
  int64_t integer_or(const std::string& key, int64_t fallback, int64_t lo, int64_t hi);
  bool boolean_or(const std::string& key, bool fallback);
  std::string choice_or(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);

  // A nested mapping (required). On error the returned node is empty and reads nothing.
  Node child(const std::string& key);
  // Reads a section with the module's read_section(Node&, P&).
  template <typename P>
  void section(const std::string& key, P& params) {
    Node n = child(key);
    if (n.ok()) read_section(n, params);
  }
  // The same for an optional section: params keep their values when the key is absent.
  template <typename P>
  void section_or_default(const std::string& key, P& params) {
    if (has(key))
      section(key, params);
    else
      note_known(key);
  }

  bool has(const std::string& key) const;
  // Keys present in this mapping, in file order (reading them is still up to the caller).
  std::vector<std::string> keys() const;
  // Records an error about `key` that a section finds itself (e.g. deadline above the period).
  // message completes "key 'a.b' ...", e.g. "must not exceed threads.x.period_ms (10)".
  void fail(const std::string& key, const std::string& message);
  // No error so far (in the whole document).
  bool ok() const;
  // "threads.safety": this node's place in the file ("" for the root).
  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const;

 private:
  friend class Document;
  Node(std::shared_ptr<State> state, std::string path);
  void note_known(const std::string& key);
  void declare_integer(const std::string& key, int64_t& value, int64_t lo, int64_t hi, const void* member,
                       std::size_t size);
  void declare(const std::string& key, Declaration::Kind kind, double lo, double hi, double compiled, double value,
               const void* member, std::size_t size);

  std::shared_ptr<State> state_;
  std::string path_;
};

class Document {
 public:
  // `path` appears in every message as given. Errors: the file cannot be read, YAML syntax, the
  // top level is not a mapping.
  static Result<Document> load(const std::string& path);
  static Result<Document> parse(const std::string& yaml_text, const std::string& name);

  Node root();
  // The first error met while reading, else the first key that no section read; nothing if all
  // is well. Call after every section has been read.
  std::optional<Error> finish() const;
  // The parameters read into members so far, in reading order.
  const std::vector<Declaration>& declarations() const;

 private:
  explicit Document(std::shared_ptr<State> state) : state_(std::move(state)) {}
  std::shared_ptr<State> state_;
};

// Loads `path` and reads its root with read_section(Node&, C&) into `config` (its values are the
// starting point), then checks that every key was read.
// With `declared`, the parameters read are copied there (tests of the shipped file).
template <typename C>
Result<C> read_document(Result<Document> doc, C config, std::vector<Declaration>* declared) {
  if (!doc) return Error{doc.error()};
  Node root = doc->root();
  read_section(root, config);
  if (auto e = doc->finish()) return *e;
  if (declared != nullptr) {
    *declared = doc->declarations();
    const char* base = reinterpret_cast<const char*>(&config);
    for (Declaration& d : *declared) {
      const char* at = static_cast<const char*>(d.member);
      d.offset = at >= base && at < base + sizeof(C) ? at - base : -1;
      d.member = nullptr;  // this object is about to be copied out
    }
  }
  return config;
}

template <typename C>
Result<C> read_file(const std::string& path, C config = C{}, std::vector<Declaration>* declared = nullptr) {
  return read_document(Document::load(path), std::move(config), declared);
}

// The same from text (tests, generated files).
template <typename C>
Result<C> read_text(const std::string& yaml_text, const std::string& name, C config = C{},
                    std::vector<Declaration>* declared = nullptr) {
  return read_document(Document::parse(yaml_text, name), std::move(config), declared);
}

}  // namespace pp::config
