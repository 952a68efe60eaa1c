// The validating reader of config/picopilot.yaml. A section reader is one small function per
// module, found by overload (argument-dependent lookup) from the section's parameter type:
//
//   void read_section(config::Node& n, SafetyParams& p) {
//     p.max_speed = n.number("max_speed", 0.0, 0.5);
//   }
//   root.section("safety", params.safety);
//
// Every key in the file must be read by some section; a missing key, an unknown key, a wrong type
// or a value out of range is an Error naming the file, line, key and the allowed values.
// The first error wins; after it, getters return their lower bound or fallback and record nothing.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace pp::config {

struct State;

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
  std::vector<std::string> texts(const std::string& key, std::size_t min_count,
                                 std::size_t max_count);

  // Optional keys: the fallback when the key is absent; a present key is validated as above.
  double number_or(const std::string& key, double fallback, double lo, double hi);
  int64_t integer_or(const std::string& key, int64_t fallback, int64_t lo, int64_t hi);
  bool boolean_or(const std::string& key, bool fallback);
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed);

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
    if (has(key)) section(key, params);
    else note_known(key);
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

 private:
  explicit Document(std::shared_ptr<State> state) : state_(std::move(state)) {}
  std::shared_ptr<State> state_;
};

// Loads `path` and reads its root with read_section(Node&, C&) into `config` (its values are the
// starting point), then checks that every key was read.
template <typename C>
Result<C> read_file(const std::string& path, C config = C{}) {
  auto doc = Document::load(path);
  if (!doc) return Error{doc.error()};
  Node root = doc->root();
  read_section(root, config);
  if (auto e = doc->finish()) return *e;
  return config;
}

// The same from text (tests, generated files).
template <typename C>
Result<C> read_text(const std::string& yaml_text, const std::string& name, C config = C{}) {
  auto doc = Document::parse(yaml_text, name);
  if (!doc) return Error{doc.error()};
  Node root = doc->root();
  read_section(root, config);
  if (auto e = doc->finish()) return *e;
  return config;
}

}  // namespace pp::config
