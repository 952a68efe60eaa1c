// The end-to-end tests' fixture: the bus and scenario loading.
#include "system_fixture.hpp"

#include <catch2/catch.hpp>

#include "map/map.hpp"
#include "scenario/scenario.hpp"

namespace pp::test {

referee::Report run_file(const std::string& file, std::optional<nodes::TeleopCommand> teleop,
                         const system::Parameters& parameters, const std::function<void(scenario::Scenario&)>& edit) {
  const Loaded loaded = load_shipped(file, edit);
  system::RunOptions options;
  options.teleop = teleop;
  options.quiet = true;
  auto r = system::run_scenario(bus(), loaded.scenario, loaded.map, parameters, options);
  INFO(r.error());
  REQUIRE(r.ok());
  return *r;
}

referee::Report run(const scenario::Scenario& scenario, const map::Map& map, const system::Parameters& parameters) {
  system::RunOptions options;
  options.quiet = true;
  auto r = system::run_scenario(bus(), scenario, map, parameters, options);
  INFO(r.error());
  REQUIRE(r.ok());
  return *r;
}

}  // namespace pp::test
