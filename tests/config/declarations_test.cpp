// Each tuning parameter is declared once, in its section reader (key, member, range; the member's
// initializer is the default). These tests hold the shipped file and its comments to those
// declarations, so adding a parameter means one declaration and one line of config/picopilot.yaml:
// - every scalar of the file is a declaration, or one of the few named choices and texts;
// - two keys never fill the same member, and each member holds what its key said;
// - the file's value is the compiled default: running without the file changes nothing;
// - the comment on each key's line states the declared range, "[lo, hi]", to the digits it shows.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/app_config.hpp"
#include "config/config.hpp"

using namespace pp;
using config::Declaration;

namespace {

std::string config_path() { return std::string(PICOPILOT_SOURCE_DIR) + "/config/picopilot.yaml"; }

// Keys read as words, not numbers (an enumeration or a name): no range to state.
const std::set<std::string> kWords = {"base.kind", "base.robot", "bus.mode", "sim.no_return", "escape.strategy"};
// Read with a conversion (2 pi + overlap): a plain getter, its range in the comment by hand.
const std::set<std::string> kDerived = {"escape.search_overlap"};

struct Loaded {
  app::AppConfig config;
  std::vector<Declaration> declared;
};

Loaded load() {
  Loaded l;
  auto c = config::read_file<app::AppConfig>(config_path(), app::AppConfig{}, &l.declared);
  INFO(c.error());
  REQUIRE(c.ok());
  l.config = *c;
  return l;
}

void collect_scalars(const YAML::Node& node, const std::string& path, std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      collect_scalars(kv.second, path.empty() ? key : path + "." + key, out);
    }
    return;
  }
  out.push_back(path);
}

// The member's value in `config`, read as the type it was declared with.
double member_value(const app::AppConfig& config, const Declaration& d) {
  const char* at = reinterpret_cast<const char*>(&config) + d.offset;
  if (d.kind == Declaration::Kind::number) {
    double v;
    std::memcpy(&v, at, sizeof v);
    return v;
  }
  if (d.kind == Declaration::Kind::boolean) {
    bool v;
    std::memcpy(&v, at, sizeof v);
    return v ? 1.0 : 0.0;
  }
  int64_t v = 0;  // integers: non-negative or int (two's complement): widen by the size
  if (d.size == 8) std::memcpy(&v, at, 8);
  if (d.size == 4) {
    int32_t w;
    std::memcpy(&w, at, 4);
    v = d.lo >= 0 ? static_cast<int64_t>(static_cast<uint32_t>(w)) : w;
  }
  if (d.size == 2) {
    int16_t w;
    std::memcpy(&w, at, 2);
    v = w;
  }
  if (d.size == 1) {
    int8_t w;
    std::memcpy(&w, at, 1);
    // A one-byte integer field, not a character: the sign extension is the point.
    v = w;  // NOLINT(bugprone-signed-char-misuse)
  }
  return static_cast<double>(v);
}

// The first "[a, b]" in the comment, as written.
bool parse_range(const std::string& comment, std::string& lo, std::string& hi) {
  static const std::regex range(R"(\[\s*([-+0-9.eE']+|[0-9.]*\s*pi)\s*,\s*([-+0-9.eE']+|[0-9.]*\s*pi)\s*\])");
  std::smatch m;
  if (!std::regex_search(comment, m, range)) return false;
  lo = m[1];
  hi = m[2];
  return true;
}

// Whether a bound as written ("0.224", "60'000", "2 pi") states `value` to the digits it shows.
bool states(std::string text, double value) {
  text.erase(std::remove(text.begin(), text.end(), '\''), text.end());
  const std::size_t pi = text.find("pi");
  if (pi != std::string::npos) {
    const std::string factor = text.substr(0, pi);
    const double f = factor.find_first_of("0123456789") == std::string::npos ? 1.0 : std::stod(factor);
    return std::fabs(f * M_PI - value) <= 1e-12;
  }
  const std::size_t dot = text.find('.');
  const bool exponent = text.find_first_of("eE") != std::string::npos;
  const int decimals = dot == std::string::npos || exponent ? 0 : static_cast<int>(text.size() - dot - 1);
  const double tolerance = exponent ? 1e-9 * std::fabs(value) : 0.5 * std::pow(10.0, -decimals);
  return std::fabs(std::stod(text) - value) <= tolerance + 1e-12;
}

bool same(double a, double b) { return a == b || std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)); }

}  // namespace

TEST_CASE("declarations: every scalar of the shipped file is a declared parameter, declared once", "[config]") {
  const Loaded l = load();
  std::map<std::string, int> declared;
  for (const Declaration& d : l.declared) ++declared[d.key];
  std::vector<std::string> scalars;
  collect_scalars(YAML::LoadFile(config_path()), "", scalars);
  REQUIRE(scalars.size() > 200);
  for (const std::string& key : scalars) {
    INFO(key);
    if (kWords.count(key) != 0 || kDerived.count(key) != 0) continue;
    CHECK(declared[key] == 1);
  }
  for (const auto& [key, n] : declared) {
    INFO(key);
    CHECK(n == 1);
  }
}

TEST_CASE("declarations: two keys never fill one member, and each member holds its key's value", "[config]") {
  const Loaded l = load();
  std::map<std::ptrdiff_t, std::string> owner;
  std::size_t placed = 0;
  for (std::size_t i = 0; i < l.declared.size(); ++i) {
    const Declaration& d = l.declared[i];
    INFO(d.key);
    if (d.offset < 0) {
      CHECK(d.key.rfind("threads.", 0) == 0);  // thread entries live in a list
      continue;
    }
    ++placed;
    const auto [it, fresh] = owner.emplace(d.offset, d.key);
    INFO("also filled by " << it->second);
    CHECK(fresh);
    CHECK(member_value(l.config, d) == d.value);
  }
  CHECK(placed > 200);
}

TEST_CASE("declarations: the shipped file's values are the compiled defaults", "[config]") {
  const Loaded l = load();
  for (const Declaration& d : l.declared) {
    INFO(d.key << ": compiled " << d.compiled << ", file " << d.value);
    // Exactly: the 30 Hz tasks' 33.333333 ms are the code's 1/30 s to the nanosecond, so a run
    // from the shipped file and a test's run from the compiled defaults are the same run.
    CHECK(same(d.compiled, d.value));
  }
}

TEST_CASE("declarations: the comment on each key's line states its range", "[config]") {
  const Loaded l = load();
  std::vector<std::string> lines;
  std::ifstream in(config_path());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (const Declaration& d : l.declared) {
    if (d.key.rfind("threads.", 0) == 0 || d.kind == Declaration::Kind::boolean) continue;
    INFO(d.key << " (line " << d.line << "): declared [" << d.lo << ", " << d.hi << "]");
    REQUIRE(d.line >= 1);
    REQUIRE(d.line <= static_cast<int>(lines.size()));
    const std::string& line = lines[d.line - 1];
    const std::size_t hash = line.find('#');
    INFO(line);
    std::string lo, hi;
    const bool stated = hash != std::string::npos && parse_range(line.substr(hash), lo, hi);
    CHECK(stated);
    if (!stated) continue;
    CHECK(states(lo, d.lo));
    CHECK(states(hi, d.hi));
  }
}
