// The end-to-end tests' fixture: the bus and scenario loading.
#include "system_fixture.hpp"

#include <catch2/catch.hpp>

#include "map/map.hpp"
#include "scenario/scenario.hpp"

namespace pp::test {

rt::Bus& bus() {
  static auto bus = rt::Bus::start(rt::BusMode::embedded, "system_tests");
  INFO(bus.error());
  REQUIRE(bus.ok());
  return **bus;
}

referee::Report run_file(const std::string& file, std::optional<nodes::TeleopCommand> teleop,
                         const system::Parameters& parameters,
                         const std::function<void(scenario::Scenario&)>& edit) {
  const std::string root = PICOPILOT_SOURCE_DIR;
  auto s = scenario::load_scenario(root + "/maps/scenarios/" + file, root + "/maps");
  INFO(s.error());
  REQUIRE(s.ok());
  if (edit) edit(*s);
  auto m = map::load_map(s->map_path);
  INFO(m.error());
  REQUIRE(m.ok());
  system::RunOptions options;
  options.teleop = teleop;
  options.quiet = true;
  auto r = system::run_scenario(bus(), *s, *m, parameters, options);
  INFO(r.error());
  REQUIRE(r.ok());
  return *r;
}

referee::Report run(const scenario::Scenario& scenario, const map::Map& map,
                    const system::Parameters& parameters) {
  system::RunOptions options;
  options.quiet = true;
  auto r = system::run_scenario(bus(), scenario, map, parameters, options);
  INFO(r.error());
  REQUIRE(r.ok());
  return *r;
}

}  // namespace pp::test
