// `picopilot drive` end to end in lockstep: a constant request through control/cmd -> safety ->
// simulated base, judged by the referee from ground truth.
#include <catch2/catch.hpp>

#include "map/map.hpp"
#include "scenario/scenario.hpp"
#include "system/system.hpp"

using namespace pp;

namespace {

// One bus (embedded RouDi) for the whole test binary: iceoryx has one runtime per process.
rt::Bus& test_bus() {
  static auto bus = rt::Bus::start(rt::BusMode::embedded, "system_tests");
  INFO(bus.error());
  REQUIRE(bus.ok());
  return **bus;
}

referee::Report drive(const std::string& scenario_file, nodes::TeleopCommand cmd) {
  const std::string root = PICOPILOT_SOURCE_DIR;
  auto s = scenario::load_scenario(root + "/maps/scenarios/" + scenario_file, root + "/maps");
  REQUIRE(s.ok());
  auto m = map::load_map(s->map_path);
  REQUIRE(m.ok());
  system::RunOptions options;
  options.teleop = cmd;
  options.quiet = true;
  auto r = system::run_scenario(test_bus(), *s, *m, system::Parameters{}, options);
  INFO(r.error());
  REQUIRE(r.ok());
  return *r;
}

}  // namespace

TEST_CASE("drive into open space moves the robot the commanded distance without collision") {
  const referee::Report r = drive("drive_open.yaml", {0.5, 0.0, 0.0, 4.0});
  CHECK(r.success);
  CHECK(r.collisions == 0);
  CHECK(r.max_speed_mps <= 0.5 + 1e-9);
  CHECK(r.max_speed_mps > 0.25);
}

TEST_CASE("drive straight into a wall stops between 5 and 15 cm from it") {
  const referee::Report r = drive("drive_wall.yaml", {0.5, 0.0, 0.0, 6.0});
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.min_clearance_m <= 0.15);
}
