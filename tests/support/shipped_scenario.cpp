// The shared bus and scenario loading of the end-to-end tests.
#include "shipped_scenario.hpp"

#include <catch2/catch.hpp>

namespace pp::test {

rt::Bus& bus() {
#ifdef PICOPILOT_TEST_BUS_EMBEDDED
  static auto bus = rt::Bus::start(rt::BusMode::embedded, "picopilot_tests");
#else
  static auto bus = rt::Bus::start(rt::BusMode::in_process, "picopilot_tests");
#endif
  INFO(bus.error());
  REQUIRE(bus.ok());
  return **bus;
}

Loaded load_shipped(const std::string& file, const std::function<void(scenario::Scenario&)>& edit) {
  const std::string root = PICOPILOT_SOURCE_DIR;
  auto s = scenario::load_scenario(root + "/maps/scenarios/" + file, root + "/maps");
  INFO(s.error());
  REQUIRE(s.ok());
  if (edit) edit(*s);
  auto m = map::load_map(s->map_path, s->map_side_path);
  INFO(m.error());
  REQUIRE(m.ok());
  return Loaded{std::move(*s), std::move(*m)};
}

}  // namespace pp::test
