// What the end-to-end test binaries (system, fault, stress) share: the one bus of the test process
// (in-process; embedded where built with PICOPILOT_TEST_BUS_EMBEDDED, the stress tests) and loading
// a shipped scenario with its map, failing the test with the loader's message when either does not
// load.
#pragma once

#include <functional>
#include <string>

#include "map/map.hpp"
#include "rt/bus.hpp"
#include "scenario/scenario.hpp"

namespace pp::test {

// The bus of this test process, started on first use (one Bus per process).
rt::Bus& bus();

struct Loaded {
  scenario::Scenario scenario;
  map::Map map;
};
// maps/scenarios/<file> and its map; `edit` may change the scenario before its map is loaded.
Loaded load_shipped(const std::string& file, const std::function<void(scenario::Scenario&)>& edit = {});

}  // namespace pp::test
