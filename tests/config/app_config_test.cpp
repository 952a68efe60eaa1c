// The shipped config/picopilot.yaml is valid and gives every task the program runs its contract.
#include "app/app_config.hpp"

#include <catch2/catch.hpp>

#include "core/robot.hpp"

using namespace pp;

TEST_CASE("app config: config/picopilot.yaml loads and covers every task", "[config]") {
  const std::string path = std::string(PICOPILOT_SOURCE_DIR) + "/config/picopilot.yaml";
  auto config = app::load_app_config(path);
  INFO(config.error());
  REQUIRE(config.ok());
  CHECK(config->robot.max_speed > 0.0);
  CHECK(config->robot.max_speed <= robot::kMaxSpeed);
  CHECK(config->robot.max_turn_rate > 0.0);
  CHECK(config->robot.max_turn_rate <= robot::kMaxTurnRate);
  CHECK(config->bus.mode == "embedded");  // the default job runs without an external RouDi
  for (const std::string& name : app::thread_names()) {
    INFO(name);
    REQUIRE(config->threads.find(name) != nullptr);
    const rt::TaskSpec spec = app::task_spec(*config, name);
    CHECK(spec.name == name);
    CHECK(spec.period > 0);
    CHECK(spec.deadline > 0);
    CHECK(spec.deadline <= spec.period);
    CHECK(spec.priority >= 1);
    CHECK(spec.priority <= 99);
  }
  const rt::TaskSpec scan = app::task_spec(*config, "demo_scan");
  CHECK(scan.period == rt::kNanosPerSecond / 30);  // 33.333333 ms in the file
  CHECK(scan.deadline == rt::from_millis(10));
  CHECK(scan.priority == 80);
  CHECK(scan.cpu == -1);
  CHECK(scan.stack_bytes == 256 * 1024);
}

TEST_CASE("app config: an error names the file and the key", "[config]") {
  const std::string path = std::string(PICOPILOT_SOURCE_DIR) + "/tests/config/bad_speed.yaml";
  auto config = app::load_app_config(path);
  REQUIRE_FALSE(config.ok());
  CHECK(config.error() == path + ":3: key 'robot.max_speed' must be a number in [0, 0.5], got 'fast'");
}

TEST_CASE("app config: a fine grid on a large map is refused before it is built", "[config]") {
  auto config = app::load_app_config(std::string(PICOPILOT_SOURCE_DIR) + "/config/picopilot.yaml");
  REQUIRE(config.ok());
  system::Parameters p = app::system_parameters(*config);
  map::Map m;
  m.source = "big.json";
  m.points = {{-90.0, -90.0}, {90.0, 90.0}};
  m.bounds = {-90.0, -90.0, 90.0, 90.0};
  CHECK_FALSE(app::check_grids(m, p).has_value());  // the shipped resolutions fit 180 m
  p.localization.field_resolution = 0.005;          // the finest the configuration allows
  const auto e = app::check_grids(m, p);
  REQUIRE(e.has_value());
  CHECK(e->message.find("localization.field_resolution 0.005 m on big.json (180 x 180 m)") != std::string::npos);
  p.localization.field_resolution = 0.02;
  p.planning.resolution = 0.01;
  REQUIRE(app::check_grids(m, p).has_value());
  CHECK(app::check_grids(m, p)->message.find("planning.resolution") != std::string::npos);
  m.points.clear();  // no map (an escape run on the robot): nothing to build
  CHECK_FALSE(app::check_grids(m, p).has_value());
}
