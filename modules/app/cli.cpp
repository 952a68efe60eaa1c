// Command-line parsing and help texts for the registered subcommands.
#include "app/cli.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "rt/version.hpp"

namespace pp::app {

// Parses words[first..] as `command`'s options and positionals and runs it (a friend of Args).
int parse_and_run(const Command& command, const std::vector<std::string>& words, std::size_t first,
                  const std::string& usage_name);

namespace {
// Function-local so registration from other files' static initializers finds it constructed.
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

const Command* find_command(const std::string& name) {
  for (const Command& c : registry()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const Command* default_command() {
  const Command* best = nullptr;
  for (const Command& c : registry()) {
    if (c.default_rank > 0 && (best == nullptr || c.default_rank > best->default_rank)) best = &c;
  }
  return best;
}

std::vector<const Command*> sorted_commands() {
  std::vector<const Command*> out;
  for (const Command& c : registry()) out.push_back(&c);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->name < b->name; });
  return out;
}

void print_options(const std::vector<OptionSpec>& options) {
  for (const OptionSpec& o : options) {
    std::string left = o.name + (o.value.empty() ? "" : " " + o.value);
    if (o.name == "--help") left = "-h, --help";
    std::printf("  %-22s %s\n", left.c_str(), o.help.c_str());
  }
}

void print_general_help() {
  std::printf(
      "picopilot: real-time multithreaded controller for the PICO robot (TU/e Mobile Robot "
      "Control)\n\n"
      "Usage: picopilot [SUBCOMMAND] [OPTIONS]\n"
      "       picopilot SUBCOMMAND --help    (or: picopilot help SUBCOMMAND)\n"
      "       picopilot --version            the version and the git commit it was built from\n\n"
      "Subcommands:\n");
  const Command* def = default_command();
  for (const Command* c : sorted_commands()) {
    std::printf("  %-12s %s%s\n", c->name.c_str(), c == def ? "(default) " : "", c->summary.c_str());
  }
  std::printf("  %-12s %s\n", "help", "this help, or help on one subcommand");
  std::printf("\nOptions of every subcommand:\n");
  print_options(common_options());
  std::printf(
      "\nExit status: 0 success, 1 failure while running (for example the bus could not start),\n"
      "2 bad command line or configuration.\n"
      "\nThe latency benchmarks are a program of their own, picopilot-bench, built beside picopilot in\n"
      "the build tree (picopilot-bench --help).\n");
}

// usage_name: "picopilot run" for a subcommand, "picopilot-bench" for a single-command program.
void print_command_help(const Command& c, const std::string& usage_name) {
  std::printf("Usage: %s [OPTIONS]%s%s\n\n%s\n", usage_name.c_str(), c.positionals.empty() ? "" : " ",
              c.positionals.c_str(), c.summary.c_str());
  if (!c.description.empty()) std::printf("\n%s\n", c.description.c_str());
  std::printf("\nOptions:\n");
  print_options(c.options);
  print_options(common_options());
}

int usage_error(const std::string& usage_name, const std::string& message) {
  std::fprintf(stderr, "%s: %s (see %s --help)\n", usage_name.c_str(), message.c_str(), usage_name.c_str());
  return kExitUsage;
}

std::string subcommand_usage(const Command& c) { return "picopilot " + c.name; }

// `--version` as the first word: prints the version line (and the caller exits 0).
bool printed_version(const std::vector<std::string>& words) {
  if (words.empty() || words[0] != "--version") return false;
  std::printf("%s\n", rt::version_line().c_str());
  return true;
}

const OptionSpec* find_option(const Command& c, const std::string& name) {
  for (const OptionSpec& o : c.options) {
    if (o.name == name) return &o;
  }
  for (const OptionSpec& o : common_options()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}
}  // namespace

bool Args::flag(const std::string& name) const {
  for (const auto& [n, v] : given_) {
    if (n == name) return true;
  }
  return false;
}

std::optional<std::string> Args::value(const std::string& name) const {
  std::optional<std::string> out;
  for (const auto& [n, v] : given_) {
    if (n == name) out = v;
  }
  return out;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  auto v = value(name);
  return v ? *v : fallback;
}

Result<double> Args::number(const std::string& name, double fallback, double lo, double hi) const {
  const auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !(d >= lo && d <= hi)) {
    char range[96];
    std::snprintf(range, sizeof range, "a number in [%g, %g]", lo, hi);
    return Error{name + " must be " + range + ", got '" + *v + "'"};
  }
  return d;
}

bool register_command(Command command) {
  registry().push_back(std::move(command));
  return true;
}

const std::vector<OptionSpec>& common_options() {
  static const std::vector<OptionSpec> options = {
      {"--config",
       "FILE",
       "configuration file (default: config/picopilot.yaml in the current directory, else the "
       "installed one (<prefix>/etc/picopilot, /etc/picopilot for /usr), else the source tree's)",
       {}},
      {"--bus",
       "MODE",
       "embedded: RouDi inside picopilot; external: connect to an iox-roudi started with "
       "config/roudi.toml (default: the configuration's bus.mode)",
       {"embedded", "external"}},
      {"--help", "", "help on this subcommand", {}},
  };
  return options;
}

int run_cli(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (printed_version(words)) return kExitOk;
  if (!words.empty() && words[0] == "help") {
    if (words.size() == 1) {
      print_general_help();
      return kExitOk;
    }
    const Command* c = find_command(words[1]);
    if (c == nullptr) return usage_error("picopilot", "unknown subcommand '" + words[1] + "'");
    print_command_help(*c, subcommand_usage(*c));
    return kExitOk;
  }
  if (!words.empty() && (words[0] == "--help" || words[0] == "-h")) {
    print_general_help();
    return kExitOk;
  }

  const Command* command = nullptr;
  std::size_t i = 0;
  if (!words.empty() && words[0].rfind('-', 0) != 0) {
    command = find_command(words[0]);
    if (command == nullptr) {
      std::string known;
      for (const Command* c : sorted_commands()) known += (known.empty() ? "" : ", ") + c->name;
      return usage_error("picopilot", "unknown subcommand '" + words[0] + "' (subcommands: " + known + ")");
    }
    i = 1;
  } else {
    command = default_command();
    if (command == nullptr) return usage_error("picopilot", "no default subcommand is registered");
  }
  return parse_and_run(*command, words, i, subcommand_usage(*command));
}

int run_single(const Command& command, int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (printed_version(words)) return kExitOk;
  return parse_and_run(command, words, 0, command.name);
}

int parse_and_run(const Command& command, const std::vector<std::string>& words, std::size_t first,
                  const std::string& usage_name) {
  Args args;
  args.command_ = command.name;
  for (std::size_t i = first; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "-h" || w == "--help") {
      print_command_help(command, usage_name);
      return kExitOk;
    }
    if (w.rfind('-', 0) != 0) {
      if (command.positionals.empty()) return usage_error(usage_name, "unexpected argument '" + w + "'");
      args.positionals_.push_back(w);
      continue;
    }
    std::string name = w, value;
    bool has_value = false;
    if (const auto eq = w.find('='); eq != std::string::npos) {
      name = w.substr(0, eq);
      value = w.substr(eq + 1);
      has_value = true;
    }
    const OptionSpec* spec = find_option(command, name);
    if (spec == nullptr) return usage_error(usage_name, "unknown option '" + name + "'");
    if (spec->value.empty()) {
      if (has_value) return usage_error(usage_name, "option " + name + " takes no value");
    } else if (!has_value) {
      if (i + 1 >= words.size()) {
        return usage_error(usage_name, "option " + name + " needs a value (" + spec->value + ")");
      }
      value = words[++i];
    }
    // A path option given as "--config=" (or "") would read or write "", whose message names nothing.
    if (value.empty() && (spec->value == "FILE" || spec->value == "F" || spec->value == "DIR")) {
      return usage_error(usage_name, "option " + name + " needs a " + (spec->value == "DIR" ? "folder" : "file") +
                                         " name (" + spec->value + "), got an empty value");
    }
    if (!spec->choices.empty() && std::find(spec->choices.begin(), spec->choices.end(), value) == spec->choices.end()) {
      std::string allowed;
      for (const auto& choice : spec->choices) allowed += (allowed.empty() ? "" : " or ") + choice;
      return usage_error(usage_name, name + " must be " + allowed + ", got '" + value + "'");
    }
    args.given_.emplace_back(name, value);
  }
  return command.run(args);
}

}  // namespace pp::app
