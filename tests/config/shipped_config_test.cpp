// The shipped config/picopilot.yaml through the whole program: the robot section's limits reach
// the safety monitor, and the cross-checks between keys of the module sections name both keys.
// (That every key is a declared parameter whose file value is the compiled default, and that the
// comments state the ranges: declarations_test.cpp.)
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <string>

#include "app/app_config.hpp"
#include "config/config.hpp"

using namespace pp;

namespace {

std::string config_path() { return std::string(PICOPILOT_SOURCE_DIR) + "/config/picopilot.yaml"; }

// The scalar at "a.b.c" (reset(), not operator=: assigning a Node would overwrite the tree).
YAML::Node leaf(const YAML::Node& root, const std::string& key) {
  YAML::Node n = root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    n.reset(n[key.substr(start, dot == std::string::npos ? std::string::npos : dot - start)]);
    if (dot == std::string::npos) return n;
    start = dot + 1;
  }
}

Result<system::Parameters> parameters_from(const std::string& yaml_text) {
  auto config = config::read_text<app::AppConfig>(yaml_text, "picopilot.yaml");
  if (!config) return Error{config.error()};
  return app::system_parameters(*config);
}

}  // namespace

TEST_CASE("shipped config: the safety monitor's limits are the robot section's", "[config]") {
  auto config = app::load_app_config(config_path());
  INFO(config.error());
  REQUIRE(config.ok());
  const system::Parameters loaded = app::system_parameters(*config);
  CHECK(loaded.safety.max_speed == config->robot.max_speed);
  CHECK(loaded.safety.max_turn == config->robot.max_turn_rate);
  CHECK(loaded.safety.max_accel == config->robot.max_accel);
  CHECK(loaded.safety.max_angular_accel == config->robot.max_angular_accel);
  // ... and the compiled ones equal them (a run without the file is the same run).
  const system::Parameters compiled{};
  CHECK(loaded.safety.max_speed == compiled.safety.max_speed);
  CHECK(loaded.safety.max_turn == compiled.safety.max_turn);
  CHECK(loaded.safety.max_accel == compiled.safety.max_accel);
  CHECK(loaded.safety.max_angular_accel == compiled.safety.max_angular_accel);
}

TEST_CASE("shipped config: new sections report range and order errors by key", "[config]") {
  const std::string path = config_path();
  auto with = [&](const std::string& key, const std::string& value) {
    YAML::Node root = YAML::LoadFile(path);
    leaf(root, key) = value;
    return parameters_from(YAML::Dump(root));
  };
  auto low = with("control.local.stop_clearance", "0.04");
  REQUIRE_FALSE(low.ok());
  CHECK_THAT(low.error(), Catch::EndsWith("key 'control.local.stop_clearance' must be a number in "
                                          "[0.05, 0.5], got 0.04"));
  auto slow = with("obstacles.static_speed", "0.25");
  REQUIRE_FALSE(slow.ok());
  CHECK_THAT(slow.error(), Catch::EndsWith("key 'obstacles.static_speed' must be below "
                                           "obstacles.dynamic_speed (0.2)"));
  auto radius = with("planning.costmap.preferred_radius", "0.2");
  REQUIRE_FALSE(radius.ok());
  CHECK_THAT(radius.error(), Catch::EndsWith("key 'planning.costmap.preferred_radius' must not be "
                                             "below planning.costmap.circumscribed_radius (0.274)"));
  auto idle = with("hospital.idle_limit_s", "25");
  REQUIRE_FALSE(idle.ok());
  CHECK_THAT(idle.error(), Catch::EndsWith("key 'hospital.idle_limit_s' must be a number in [1, 24], got 25"));
  auto brake = with("safety.fault_brake", "1.5");
  REQUIRE_FALSE(brake.ok());
  CHECK_THAT(brake.error(), Catch::EndsWith("key 'safety.fault_brake' must not be below safety.max_brake (2)"));
  auto travel = with("escape.corridor.min_travel", "3.6");
  REQUIRE_FALSE(travel.ok());
  CHECK_THAT(travel.error(),
             Catch::EndsWith("key 'escape.corridor.min_travel' must not exceed escape.stop_travel (3.5)"));
  auto turn = with("control.limits.max_turn", "1.3");
  REQUIRE_FALSE(turn.ok());
  CHECK_THAT(turn.error(), Catch::EndsWith("key 'control.limits.max_turn' must be a number in [0.05, 1.2], got 1.3"));
}

TEST_CASE("shipped config: a misspelt key in a new section is named with a hint", "[config]") {
  YAML::Node root = YAML::LoadFile(config_path());
  root["control"]["recovery"]["total_budget"] = "90";
  root["control"]["recovery"].remove("total_budget_s");
  auto p = parameters_from(YAML::Dump(root));
  REQUIRE_FALSE(p.ok());
  CHECK_THAT(p.error(), Catch::EndsWith("missing key 'control.recovery.total_budget_s' (a number in "
                                        "[1, 3600]); is 'control.recovery.total_budget' a misspelling?"));
}
