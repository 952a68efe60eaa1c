// The robot profile: the shipped one loads, and bad values are refused with file and key.
#include "ros_link/robot_profile.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

namespace pp::ros_link {

TEST_CASE("the shipped robot profile is PICO's") {
  auto p = load_robot_profile(PICOPILOT_SOURCE_DIR "/config/robots/pico.yaml");
  REQUIRE(p.ok());
  CHECK(p->name == "pico");
  CHECK(p->topics.laser == "/pico/laser");
  CHECK(p->topics.odom == "/pico/odom");
  CHECK(p->topics.cmd_vel == "/pico/cmd_vel");
  CHECK(p->topics.open_door == "/pico/open_door");
  CHECK(p->topics.speak == "/pico/speak");
  CHECK(p->frames.odom == "odomframe");
  CHECK(p->max_speed == 0.5);
  CHECK(p->max_turn_rate == 1.2);
  CHECK(p->sensor_timeout_s == 0.25);
}

TEST_CASE("a bad robot profile names the file and the key") {
  const std::string path = "/tmp/picopilot_bad_profile.yaml";
  std::ifstream in(PICOPILOT_SOURCE_DIR "/config/robots/pico.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    std::ofstream(path) << text;
    return load_robot_profile(path);
  };
  auto fast = with("max_speed: 0.5", "max_speed: 0.8");
  REQUIRE_FALSE(fast.ok());
  CHECK(fast.error().find(path) != std::string::npos);
  CHECK(fast.error().find("limits.max_speed") != std::string::npos);
  auto wide = with("y_max: 0.20", "y_max: 0.30");
  REQUIRE_FALSE(wide.ok());
  CHECK(wide.error().find("footprint") != std::string::npos);
  auto relative = with("laser: /pico/laser          #", "laser: pico/laser          #");
  REQUIRE_FALSE(relative.ok());
  CHECK(relative.error().find("pico/laser") != std::string::npos);
  auto missing = with("  sensor_timeout: 0.25", "  # sensor_timeout: 0.25");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().find("sensor_timeout") != std::string::npos);
}

}  // namespace pp::ros_link
