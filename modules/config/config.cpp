// yaml-cpp behind the validating Node: typed getters with ranges, and the bookkeeping of which keys
// each section asked for, so a key nobody reads (a typo, a removed parameter) is an error.
#include "config/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/input_file.hpp"

namespace pp::config {

struct State {
  std::string file;
  YAML::Node root;
  std::optional<Error> error;
  std::map<std::string, YAML::Node> mappings;             // path -> mapping read with child()
  std::map<std::string, std::vector<std::string>> known;  // path -> keys asked for, in order
  std::set<std::string> read;                             // full paths of keys read
  std::vector<Declaration> declarations;
};

namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// "got ..." for an error message.
std::string describe(const YAML::Node& v) {
  if (!v.IsDefined() || v.IsNull()) return "nothing";
  if (v.IsSequence()) return "a list";
  if (v.IsMap()) return "a mapping";
  double d;
  if (YAML::convert<double>::decode(v, d)) return v.Scalar();
  return "'" + v.Scalar() + "'";
}

std::string location(const State& s, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return s.file;
  return s.file + ":" + std::to_string(m.line + 1);
}

// The key node of `key` in mapping m (undefined node if absent). Iterates instead of m[key] so a
// lookup never inserts and works on const nodes.
YAML::Node find_key(const YAML::Node& m, const std::string& key) {
  if (m.IsMap()) {
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node find(const YAML::Node& m, const std::string& key) {
  if (m.IsMap()) {
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

namespace {
void remember(State& s, const std::string& path, const std::string& key);  // below
}  // namespace

Node::Node(std::shared_ptr<State> state, std::string path) : state_(std::move(state)), path_(std::move(path)) {}

bool Node::ok() const { return !state_->error.has_value(); }

std::string Node::key_path(const std::string& key) const { return join(path_, key); }

bool Node::has(const std::string& key) const {
  remember(*state_, path_, key);  // asking counts as knowing the key
  auto it = state_->mappings.find(path_);
  return it != state_->mappings.end() && find(it->second, key).IsDefined();
}

std::vector<std::string> Node::keys() const {
  std::vector<std::string> out;
  auto it = state_->mappings.find(path_);
  if (it == state_->mappings.end()) return out;
  for (auto kv = it->second.begin(); kv != it->second.end(); ++kv) {
    if (kv->first.IsScalar()) out.push_back(kv->first.Scalar());
  }
  return out;
}

void Node::fail(const std::string& key, const std::string& message) {
  if (!ok()) return;
  const YAML::Node& m = state_->mappings[path_];
  const YAML::Node k = find_key(m, key);
  state_->error = Error{location(*state_, k.IsDefined() ? k : m) + ": key '" + key_path(key) + "' " + message};
}

namespace {
// Levenshtein distance, for the "misspelling?" hint.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

void remember(State& s, const std::string& path, const std::string& key) {
  auto& keys = s.known[path];
  for (const auto& k : keys) {
    if (k == key) return;
  }
  keys.push_back(key);
}

// Looks `key` up for a getter: remembers it as known, marks it read, records "missing" when it is
// required and absent. Nothing after an earlier error.
std::optional<YAML::Node> lookup(State& s, const std::string& path, const std::string& key, bool required,
                                 const std::string& expectation) {
  remember(s, path, key);
  if (s.error) return std::nullopt;
  const YAML::Node& mapping = s.mappings[path];
  const YAML::Node value = find(mapping, key);
  if (!value.IsDefined()) {
    if (required) {
      std::string hint;
      for (auto it = mapping.begin(); it != mapping.end() && hint.empty(); ++it) {
        const std::string other = it->first.IsScalar() ? it->first.Scalar() : "";
        if (!other.empty() && edit_distance(other, key) <= 2) {
          hint = "; is '" + join(path, other) + "' a misspelling?";
        }
      }
      s.error = Error{(path.empty() ? s.file : location(s, mapping)) + ": missing key '" + join(path, key) + "' (" +
                      expectation + ")" + hint};
    }
    return std::nullopt;
  }
  s.read.insert(join(path, key));
  return value;
}

// Records "key ... must be ..., got ..." at the key's line (an empty value's own mark is on the
// next line); list items are located by their own mark.
void wrong(State& s, const std::string& path, const std::string& key, const YAML::Node& value,
           const std::string& expectation) {
  const YAML::Node k = find_key(s.mappings[path], key);
  s.error = Error{location(s, k.IsDefined() ? k : value) + ": key '" + join(path, key) + "' must be " + expectation +
                  ", got " + describe(value)};
}

std::string range(double lo, double hi) { return "a number in [" + format_number(lo) + ", " + format_number(hi) + "]"; }

std::string int_range(int64_t lo, int64_t hi) {
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

bool decode_number(const YAML::Node& value, double lo, double hi, double& out) {
  return value.IsScalar() && YAML::convert<double>::decode(value, out) && out >= lo && out <= hi;
}

bool decode_integer(const YAML::Node& value, int64_t lo, int64_t hi, int64_t& out) {
  long long v;
  if (!value.IsScalar() || !YAML::convert<long long>::decode(value, v)) return false;
  out = v;
  return v >= lo && v <= hi;
}

std::string one_of(const std::vector<std::string>& allowed) {
  std::string s = "one of ";
  for (std::size_t i = 0; i < allowed.size(); ++i) s += (i ? ", " : "") + allowed[i];
  return s;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v) {
    if (x == s) return true;
  }
  return false;
}
}  // namespace

void Node::note_known(const std::string& key) { remember(*state_, path_, key); }

double Node::number_or(const std::string& key, double fallback, double lo, double hi) {
  const auto value = lookup(*state_, path_, key, false, range(lo, hi));
  double v;
  if (!value) return fallback;
  if (!decode_number(*value, lo, hi, v)) {
    wrong(*state_, path_, key, *value, range(lo, hi));
    return fallback;
  }
  return v;
}

double Node::number(const std::string& key, double lo, double hi) {
  const auto value = lookup(*state_, path_, key, true, range(lo, hi));
  double v;
  if (!value) return lo;
  if (!decode_number(*value, lo, hi, v)) {
    wrong(*state_, path_, key, *value, range(lo, hi));
    return lo;
  }
  return v;
}

int64_t Node::integer_or(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) {
  const auto value = lookup(*state_, path_, key, false, int_range(lo, hi));
  int64_t v;
  if (!value) return fallback;
  if (!decode_integer(*value, lo, hi, v)) {
    wrong(*state_, path_, key, *value, int_range(lo, hi));
    return fallback;
  }
  return v;
}

int64_t Node::integer(const std::string& key, int64_t lo, int64_t hi) {
  const auto value = lookup(*state_, path_, key, true, int_range(lo, hi));
  int64_t v;
  if (!value) return lo;
  if (!decode_integer(*value, lo, hi, v)) {
    wrong(*state_, path_, key, *value, int_range(lo, hi));
    return lo;
  }
  return v;
}

void Node::declare(const std::string& key, Declaration::Kind kind, double lo, double hi, double compiled, double value,
                   const void* member, std::size_t size) {
  Declaration d;
  d.key = key_path(key);
  d.kind = kind;
  d.lo = lo;
  d.hi = hi;
  d.compiled = compiled;
  d.value = value;
  d.member = member;
  d.size = size;
  auto m = state_->mappings.find(path_);
  if (m != state_->mappings.end()) d.line = find_key(m->second, key).Mark().line + 1;
  state_->declarations.push_back(std::move(d));
}

void Node::number(const std::string& key, double& member, double lo, double hi) {
  const bool fine = ok();
  const double v = number(key, lo, hi);
  if (!fine || !ok()) return;
  declare(key, Declaration::Kind::number, lo, hi, member, v, &member, sizeof member);
  member = v;
}

void Node::declare_integer(const std::string& key, int64_t& value, int64_t lo, int64_t hi, const void* member,
                           std::size_t size) {
  const bool fine = ok();
  const int64_t v = integer(key, lo, hi);
  if (!fine || !ok()) return;
  declare(key, Declaration::Kind::integer, static_cast<double>(lo), static_cast<double>(hi), static_cast<double>(value),
          static_cast<double>(v), member, size);
  value = v;
}

void Node::boolean(const std::string& key, bool& member) {
  const bool fine = ok();
  const bool v = boolean(key);
  if (!fine || !ok()) return;
  declare(key, Declaration::Kind::boolean, 0.0, 1.0, member ? 1.0 : 0.0, v ? 1.0 : 0.0, &member, sizeof member);
  member = v;
}

bool Node::boolean_or(const std::string& key, bool fallback) {
  const auto value = lookup(*state_, path_, key, false, "true or false");
  bool v;
  if (!value) return fallback;
  if (!value->IsScalar() || !YAML::convert<bool>::decode(*value, v)) {
    wrong(*state_, path_, key, *value, "true or false");
    return fallback;
  }
  return v;
}

bool Node::boolean(const std::string& key) {
  const auto value = lookup(*state_, path_, key, true, "true or false");
  bool v;
  if (!value) return false;
  if (!value->IsScalar() || !YAML::convert<bool>::decode(*value, v)) {
    wrong(*state_, path_, key, *value, "true or false");
    return false;
  }
  return v;
}

std::string Node::text(const std::string& key) {
  const auto value = lookup(*state_, path_, key, true, "a string");
  if (!value) return {};
  if (!value->IsScalar()) {
    wrong(*state_, path_, key, *value, "a string");
    return {};
  }
  return value->Scalar();
}

std::string Node::choice_or(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& allowed) {
  const auto value = lookup(*state_, path_, key, false, one_of(allowed));
  if (!value) return fallback;
  if (!value->IsScalar() || !contains(allowed, value->Scalar())) {
    wrong(*state_, path_, key, *value, one_of(allowed));
    return fallback;
  }
  return value->Scalar();
}

std::string Node::choice(const std::string& key, const std::vector<std::string>& allowed) {
  std::string fallback = allowed.empty() ? std::string() : allowed.front();
  const auto value = lookup(*state_, path_, key, true, one_of(allowed));
  if (!value) return fallback;
  if (!value->IsScalar() || !contains(allowed, value->Scalar())) {
    wrong(*state_, path_, key, *value, one_of(allowed));
    return fallback;
  }
  return value->Scalar();
}

std::vector<double> Node::numbers(const std::string& key, double lo, double hi, std::size_t min_count,
                                  std::size_t max_count) {
  const std::string expectation = "a list of " + std::to_string(min_count) + " to " + std::to_string(max_count) +
                                  " numbers in [" + format_number(lo) + ", " + format_number(hi) + "]";
  const auto value = lookup(*state_, path_, key, true, expectation);
  if (!value) return {};
  if (!value->IsSequence() || value->size() < min_count || value->size() > max_count) {
    wrong(*state_, path_, key, *value, expectation);
    return {};
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < value->size(); ++i) {
    const YAML::Node item = (*value)[i];
    double v;
    if (!decode_number(item, lo, hi, v)) {
      wrong(*state_, path_, key + "[" + std::to_string(i) + "]", item, range(lo, hi));
      return {};
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Node::texts(const std::string& key, std::size_t min_count, std::size_t max_count) {
  const std::string expectation =
      "a list of " + std::to_string(min_count) + " to " + std::to_string(max_count) + " strings";
  const auto value = lookup(*state_, path_, key, true, expectation);
  if (!value) return {};
  if (!value->IsSequence() || value->size() < min_count || value->size() > max_count) {
    wrong(*state_, path_, key, *value, expectation);
    return {};
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value->size(); ++i) {
    const YAML::Node item = (*value)[i];
    if (!item.IsScalar()) {
      wrong(*state_, path_, key + "[" + std::to_string(i) + "]", item, "a string");
      return {};
    }
    out.push_back(item.Scalar());
  }
  return out;
}

Node Node::child(const std::string& key) {
  const std::string full = key_path(key);
  const auto value = lookup(*state_, path_, key, true, "a mapping");
  if (!value) return Node(state_, full);
  if (!value->IsMap()) {
    wrong(*state_, path_, key, *value, "a mapping");
    return Node(state_, full);
  }
  state_->mappings[full] = *value;
  return Node(state_, full);
}

Result<Document> Document::parse(const std::string& yaml_text, const std::string& name) {
  auto state = std::make_shared<State>();
  state->file = name;
  try {
    state->root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return Error{name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                 ": YAML syntax error: " + e.msg};
  }
  if (!state->root.IsMap()) {
    return Error{name + ": the top level must be a mapping of sections, got " + describe(state->root)};
  }
  state->mappings[""] = state->root;
  return Document(state);
}

Result<Document> Document::load(const std::string& path) {
  if (auto bad = check_input_file(path, "the YAML file")) return *bad;
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot read the file (" + std::strerror(errno) + ")"};
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

Node Document::root() { return Node(state_, ""); }

const std::vector<Declaration>& Document::declarations() const { return state_->declarations; }

namespace {
// The first problem in file order: a duplicate key, or a key that no section read.
std::optional<Error> check_keys(const State& s, const YAML::Node& mapping, const std::string& path) {
  std::set<std::string> seen;
  for (auto it = mapping.begin(); it != mapping.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    const std::string full = join(path, key);
    if (!seen.insert(key).second) {
      return Error{location(s, it->first) + ": duplicate key '" + full + "'"};
    }
    if (s.read.count(full) == 0) {
      std::string known;
      auto k = s.known.find(path);
      if (k != s.known.end()) {
        for (const auto& name : k->second) known += (known.empty() ? "" : ", ") + name;
      }
      return Error{location(s, it->first) + ": unknown key '" + full + "' (" +
                   (known.empty() ? std::string("nothing is read here") : "known: " + known) + ")"};
    }
    auto child = s.mappings.find(full);
    if (child != s.mappings.end()) {
      if (auto e = check_keys(s, child->second, full)) return e;
    }
  }
  return std::nullopt;
}
}  // namespace

std::optional<Error> Document::finish() const {
  if (state_->error) return state_->error;
  return check_keys(*state_, state_->root, "");
}

}  // namespace pp::config
