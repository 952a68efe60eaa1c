// Shared by the end-to-end tests: one bus per test binary and a one-call lockstep run of a
// shipped scenario.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "../support/shipped_scenario.hpp"
#include "map/map.hpp"
#include "referee/report.hpp"
#include "rt/bus.hpp"
#include "system/system.hpp"

namespace pp::test {

// Runs maps/scenarios/<file> in lockstep; with `teleop`, as `picopilot drive` does.
// `edit` may change the loaded scenario first (seed, order).
referee::Report run_file(const std::string& file, std::optional<nodes::TeleopCommand> teleop = std::nullopt,
                         const system::Parameters& parameters = {},
                         const std::function<void(scenario::Scenario&)>& edit = {});

// Runs a scenario built in code on `map` in lockstep.
referee::Report run(const scenario::Scenario& scenario, const map::Map& map, const system::Parameters& parameters = {});

}  // namespace pp::test
