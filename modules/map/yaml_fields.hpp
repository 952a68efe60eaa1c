// Internal to the grid-map readers (grid_load.cpp, side_file.cpp): the one way they report a bad
// key and read a number, so that both files word their errors alike ("<file>: key 'k': ...").
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>

namespace pp::map::detail {

// Thrown by the readers, caught at their entry point and returned as an Error.
struct YamlFailure {
  std::string message;
};

inline std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] inline void yaml_fail(const std::string& file, const std::string& key, const std::string& message) {
  throw YamlFailure{file + ": key '" + key + "': " + message};
}

// A finite number written as one scalar; yaml-cpp's own conversion would take "1.5abc" as 1.5.
inline double yaml_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) yaml_fail(file, key, "must be a number");
  const std::string& s = n.Scalar();
  std::size_t used = 0;
  double d = 0.0;
  try {
    d = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty()) yaml_fail(file, key, "must be a number, not '" + s + "'");
  if (!std::isfinite(d)) yaml_fail(file, key, "must be finite, not " + s);
  return d;
}

}  // namespace pp::map::detail
