// Bad configurations: the shipped config/picopilot.yaml with one value or key made wrong, and files
// that are not files. load_app_config must refuse each naming the file and the key (exit 2 at the
// command line).
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "app/app_config.hpp"
#include "bad_files.hpp"

using bad_input::Case;
using bad_input::edit;
using bad_input::write_file;

namespace {

std::string shipped() {
  std::ifstream in(std::string(PICOPILOT_SOURCE_DIR) + "/config/picopilot.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Case> bad_configs(const std::string& good) {
  auto bad = [&good](const std::string& name, const std::string& from, const std::string& to,
                     std::vector<std::string> expect) {
    return Case{name, edit(good, from, to), std::move(expect)};
  };
  return {
      bad("max_speed 1e300", "max_speed: 0.497", "max_speed: 1e300", {"key 'robot.max_speed'", "[0, 0.5]"}),
      bad("max_speed -1", "max_speed: 0.497", "max_speed: -1", {"key 'robot.max_speed'", "[0, 0.5]"}),
      bad("max_speed .nan", "max_speed: 0.497", "max_speed: .nan", {"key 'robot.max_speed'"}),
      bad("max_speed .inf", "max_speed: 0.497", "max_speed: .inf", {"key 'robot.max_speed'"}),
      bad("max_speed text", "max_speed: 0.497", "max_speed: fast", {"key 'robot.max_speed'", "'fast'"}),
      bad("max_speed given twice", "max_speed: 0.497", "max_speed: 0.497\n  max_speed: 0.1",
          {"duplicate key 'robot.max_speed'"}),
      bad("robot section given twice", "\nbus:", "\nrobot: {max_speed: 0.1}\nbus:", {"duplicate key 'robot'"}),
      bad("unknown key in robot", "max_speed: 0.497", "max_speed: 0.497\n  max_sped: 0.4",
          {"unknown key 'robot.max_sped'"}),
      bad("unknown section", "\nbus:", "\nweather: {rain: true}\nbus:", {"unknown key 'weather'"}),
      bad("bus mode shared", "mode: embedded", "mode: shared", {"key 'bus.mode'"}),
      bad("priority 100", "safety:       {period_ms: 10, deadline_ms: 5, priority: 90",
          "safety:       {period_ms: 10, deadline_ms: 5, priority: 100", {"threads.safety.priority"}),
      bad("period 1e300 ms", "safety:       {period_ms: 10,", "safety:       {period_ms: 1e300,",
          {"threads.safety.period_ms"}),
      bad("print period 1e300 s", "print_period_s: 1.0", "print_period_s: 1e300", {"key 'health.print_period_s'"}),
      bad("field resolution 1e-9", "field_resolution:", "field_resolution: 1e-9\n  old_field_resolution:",
          {"key 'localization.field_resolution'"}),
      bad("robot a list", "robot:\n", "robot: [1, 2]\nold_robot:\n", {"'robot'"}),
      {"not YAML", "robot: {max_speed: [", {"YAML syntax error"}},
      {"a list, not a mapping", "- 1\n- 2\n", {"the top level must be a mapping"}},
      {"empty file", "", {"the top level must be a mapping of sections, got nothing"}},
  };
}

std::string load_error(const std::string& path) {
  const auto c = pp::app::load_app_config(path);
  REQUIRE_FALSE(c.ok());
  return c.error();
}

}  // namespace

TEST_CASE("bad configurations: the shipped one loads, each bad one is refused naming the file and the key",
          "[bad_input]") {
  const std::string good = shipped();
  const std::string path = write_file("good_config.yaml", good);
  {
    const auto c = pp::app::load_app_config(path);
    INFO((c.ok() ? "" : c.error()));
    REQUIRE(c.ok());
  }
  bad_input::check_cases(bad_configs(good), "bad_config", ".yaml", ":", load_error);
}

TEST_CASE("bad configurations: only regular files below 16 MiB are read", "[bad_input]") {
  bad_input::check_file_kinds("YAML", ".yaml", load_error);
  SECTION("no such file") {
    CHECK(load_error("/nonexistent/c.yaml") == "/nonexistent/c.yaml: cannot read the file (No such file or directory)");
  }
  SECTION("an empty name") { CHECK(load_error("") == "no file name given for the YAML file"); }
}
