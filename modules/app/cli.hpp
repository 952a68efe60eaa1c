// The command line: a tiny registry of subcommands, each defined in its own file and registered
// from a static initializer, so adding one (run, drive, hospital, ...) touches no central list:
//
//   static const bool registered = pp::app::register_command({"drive", "summary", "details",
//       {{"--speed", "V", "forward speed in m/s"}}, "", run_drive});
//
// Every subcommand also takes the common options (--config, --bus, --help).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace pp::app {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // something failed at run time (e.g. the bus could not start)
constexpr int kExitUsage = 2;    // bad command line or configuration

struct OptionSpec {
  std::string name;                  // "--duration"
  std::string value;                 // "S"; empty: a flag that takes no value
  std::string help;                  // one line, including the default
  std::vector<std::string> choices;  // if not empty, the value must be one of these
};

struct Command;

class Args {
 public:
  const std::string& command() const { return command_; }
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;  // the last one given
  std::string value_or(const std::string& name, const std::string& fallback) const;
  // The option as a number in [lo, hi] (fallback when absent); the Error names the option.
  Result<double> number(const std::string& name, double fallback, double lo, double hi) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  friend int parse_and_run(const Command& command, const std::vector<std::string>& words, std::size_t first,
                           const std::string& usage_name);
  std::string command_;
  std::vector<std::pair<std::string, std::string>> given_;  // name, value ("" for flags)
  std::vector<std::string> positionals_;
};

struct Command {
  std::string name;
  std::string summary;      // one line for picopilot --help
  std::string description;  // for picopilot NAME --help; may span lines
  std::vector<OptionSpec> options;
  std::string positionals;  // e.g. "CABINET..."; empty: no positional arguments accepted
  std::function<int(const Args&)> run;
  // With no subcommand named, the registered command with the highest rank (> 0) runs.
  int default_rank = 0;
};

// Registers a subcommand; returns true (for use in a static initializer).
bool register_command(Command command);
const std::vector<OptionSpec>& common_options();
// Parses the command line, prints help or errors, runs the subcommand; returns the exit status.
int run_cli(int argc, char** argv);
// A program that is one command (picopilot-bench): argv[1..] are `command`'s options and
// positionals (its name is the program's, in its help and errors); --version as in run_cli.
int run_single(const Command& command, int argc, char** argv);

}  // namespace pp::app
