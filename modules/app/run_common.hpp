// What every simulated-run subcommand (run, drive, hospital, escape) shares: the common options,
// loading the configuration, scenario and map with clear errors, running, and the verdict
// (summary printed, report JSON written, exit status from the referee).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "map/map.hpp"
#include "scenario/scenario.hpp"
#include "system/system.hpp"

namespace pp::app {

// --lockstep, --realtime, --report, --record, --video, --view, --seed, --quiet, --base, --robot.
std::vector<OptionSpec> run_options();
// The same without --lockstep, for runs that can only use the real clock (sim, safety, controller).
std::vector<OptionSpec> realtime_run_options();

// The maps/ folder: next to the working directory's config/ if present, else the source tree's.
std::string maps_dir();

// The robot profile for --base ros: --robot, else base.robot relative to the configuration's folder.
std::string robot_profile_path(const Args& args, const std::string& config_path, const std::string& configured);

// --seed as the scenario's seed is written (0 to 2^64-1), fallback when absent.
Result<uint64_t> seed_option(const Args& args, uint64_t fallback);
// Loads the scenario file (errors name the file and key); --seed overrides its seed.
Result<scenario::Scenario> load_scenario_arg(const Args& args, const std::string& path);
// The one SCENARIO.yaml positional of run, sim, safety and controller, loaded; on an error it
// prints "picopilot COMMAND: ..." and gives nothing (the exit status is then kExitUsage).
std::optional<scenario::Scenario> scenario_positional(const Args& args);

// The outputs, checked before a run starts: --report F must be a file in a folder that exists and
// can be written, --record DIR (record_dir, may be the subcommand's default) is made now. The
// message names the option; nothing when all is well.
std::optional<std::string> check_outputs(const Args& args, const std::string& record_dir);

// Runs the scenario with the options given and prints the referee's summary. The map is the
// scenario's map file unless `map` is given (a generated room). Returns the exit status:
// 0 success, 1 the mission failed, 2 bad input. options.part other than all (the two-process
// setup) connects to an external RouDi under the name picopilot-<command>.
int run_and_judge(const Args& args, const scenario::Scenario& scenario, system::RunOptions options,
                  const map::Map* map = nullptr);

}  // namespace pp::app
