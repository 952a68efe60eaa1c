// The config reader: each kind of error names the file, line, key and what is allowed; typed
// getters, optional keys, sections and unknown-key detection.
#include "config/config.hpp"

#include <catch2/catch.hpp>

#include "config/bus_params.hpp"
#include "config/health_params.hpp"
#include "config/robot_limits.hpp"
#include "config/thread_params.hpp"

using namespace pp;
using namespace pp::config;

namespace {
struct TestConfig {
  RobotLimits robot;
  ThreadsConfig threads{{"safety", "control"}};
  BusParams bus;
  HealthParams health;
};

void read_section(Node& root, TestConfig& c) {
  root.section("robot", c.robot);
  root.section("threads", c.threads);
  root.section("bus", c.bus);
  root.section("health", c.health);
}

const char* kValid = R"(robot:
  max_speed: 0.4
  max_turn_rate: 1.0
  max_accel: 0.8
  max_angular_accel: 2.0
threads:
  safety: {period_ms: 10, deadline_ms: 5, priority: 90, cpu: -1}
  control:
    period_ms: 50
    deadline_ms: 20
    priority: 60
    cpu: 0
    stack_kb: 512
bus:
  mode: external
health:
  print_period_s: 0
)";

// kValid with one line replaced (1-based line number).
std::string with_line(int line, const std::string& text) {
  std::string s = kValid, out;
  int n = 1;
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t end = s.find('\n', start);
    const std::string l = s.substr(start, end - start);
    out += (n == line ? text : l) + "\n";
    start = end + 1;
    ++n;
  }
  return out;
}

std::string error_of(const std::string& text) {
  auto r = read_text<TestConfig>(text, "test.yaml");
  REQUIRE_FALSE(r.ok());
  return r.error();
}
}  // namespace

TEST_CASE("config: a valid file fills every section", "[config]") {
  auto r = read_text<TestConfig>(kValid, "test.yaml");
  REQUIRE(r.ok());
  CHECK(r->robot.max_speed == 0.4);
  CHECK(r->robot.max_turn_rate == 1.0);
  CHECK(r->robot.max_accel == 0.8);
  CHECK(r->robot.max_angular_accel == 2.0);
  const ThreadParams* safety = r->threads.find("safety");
  REQUIRE(safety != nullptr);
  CHECK(safety->period_ms == 10.0);
  CHECK(safety->deadline_ms == 5.0);
  CHECK(safety->priority == 90);
  CHECK(safety->cpu == -1);
  CHECK(safety->stack_kb == 256);  // optional, default
  const ThreadParams* control = r->threads.find("control");
  REQUIRE(control != nullptr);
  CHECK(control->cpu == 0);
  CHECK(control->stack_kb == 512);
  CHECK(r->threads.find("mission") == nullptr);
  CHECK(r->bus.mode == "external");
  CHECK(r->health.print_period_s == 0.0);
}

TEST_CASE("config: wrong type", "[config]") {
  CHECK(error_of(with_line(2, "  max_speed: fast")) ==
        "test.yaml:2: key 'robot.max_speed' must be a number in [0, 0.5], got 'fast'");
  CHECK(error_of(with_line(7, "  safety: {period_ms: 10, deadline_ms: 5, priority: 3.5, cpu: -1}")) ==
        "test.yaml:7: key 'threads.safety.priority' must be an integer in [1, 99], got 3.5");
  CHECK(error_of("robot: 5\n") == "test.yaml:1: key 'robot' must be a mapping, got 5");
  CHECK(error_of(with_line(2, "  max_speed: [1, 2]")) ==
        "test.yaml:2: key 'robot.max_speed' must be a number in [0, 0.5], got a list");
  CHECK(error_of(with_line(2, "  max_speed:")) ==
        "test.yaml:2: key 'robot.max_speed' must be a number in [0, 0.5], got nothing");
}

TEST_CASE("config: out of range", "[config]") {
  CHECK(error_of(with_line(2, "  max_speed: 0.7")) ==
        "test.yaml:2: key 'robot.max_speed' must be a number in [0, 0.5], got 0.7");
  CHECK(error_of(with_line(3, "  max_turn_rate: -1")) ==
        "test.yaml:3: key 'robot.max_turn_rate' must be a number in [0, 1.2], got -1");
  CHECK(error_of(with_line(7, "  safety: {period_ms: 10, deadline_ms: 5, priority: 100, cpu: -1}")) ==
        "test.yaml:7: key 'threads.safety.priority' must be an integer in [1, 99], got 100");
  CHECK(error_of(with_line(7, "  safety: {period_ms: 10, deadline_ms: 5, priority: 9, cpu: -2}")) ==
        "test.yaml:7: key 'threads.safety.cpu' must be an integer in [-1, " + std::to_string(max_cpu_index()) +
            "], got -2");
  CHECK(error_of(with_line(2, "  max_speed: .nan")) ==
        "test.yaml:2: key 'robot.max_speed' must be a number in [0, 0.5], got .nan");
}

TEST_CASE("config: not one of the allowed values", "[config]") {
  CHECK(error_of(with_line(15, "  mode: shared")) ==
        "test.yaml:15: key 'bus.mode' must be one of embedded, external, got 'shared'");
}

TEST_CASE("config: a value that breaks a rule between keys", "[config]") {
  CHECK(error_of(with_line(7, "  safety: {period_ms: 10, deadline_ms: 12, priority: 9, cpu: -1}")) ==
        "test.yaml:7: key 'threads.safety.deadline_ms' must not exceed threads.safety.period_ms (10)");
}

TEST_CASE("config: missing key", "[config]") {
  CHECK(error_of(with_line(3, "")) == "test.yaml:2: missing key 'robot.max_turn_rate' (a number in [0, 1.2])");
  CHECK(error_of(with_line(16, "")) == "test.yaml: missing key 'health' (a mapping)");
  // A task the program runs must have its entry.
  CHECK(error_of(with_line(7, "")) == "test.yaml:8: missing key 'threads.safety' (a mapping)");
}

TEST_CASE("config: a misspelt required key is named in the missing-key error", "[config]") {
  CHECK(error_of(with_line(7, "  safty: {period_ms: 10, deadline_ms: 5, priority: 90, cpu: -1}")) ==
        "test.yaml:7: missing key 'threads.safety' (a mapping); is 'threads.safty' a misspelling?");
}

TEST_CASE("config: unknown key", "[config]") {
  CHECK(error_of(std::string(kValid) + "safty:\n  x: 1\n") ==
        "test.yaml:18: unknown key 'safty' (known: robot, threads, bus, health)");
  CHECK(error_of(with_line(13, "    stack_kb: 512\n  mission: {period_ms: 1}")) ==
        "test.yaml:14: unknown key 'threads.mission' (known: safety, control)");
  CHECK(error_of(with_line(13, "    stack_kb: 512\n    priorty: 3")) ==
        "test.yaml:14: unknown key 'threads.control.priorty' (known: period_ms, deadline_ms, "
        "priority, cpu, stack_kb)");
  CHECK(error_of(with_line(17, "  print_period_s: 0\n  colour: red")) ==
        "test.yaml:18: unknown key 'health.colour' (known: print_period_s)");
}

TEST_CASE("config: duplicate key", "[config]") {
  CHECK(error_of(with_line(3, "  max_turn_rate: 1.0\n  max_speed: 0.1")) ==
        "test.yaml:4: duplicate key 'robot.max_speed'");
}

TEST_CASE("config: file and syntax errors", "[config]") {
  auto missing = Document::load("no/such/picopilot.yaml");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == "no/such/picopilot.yaml: cannot read the file (No such file or directory)");
  auto syntax = Document::parse("robot:\n  max_speed: [1, 2\n", "bad.yaml");
  REQUIRE_FALSE(syntax.ok());
  CHECK_THAT(syntax.error(), Catch::StartsWith("bad.yaml:3:1: YAML syntax error: "));
  auto list = Document::parse("- 1\n- 2\n", "list.yaml");
  REQUIRE_FALSE(list.ok());
  CHECK(list.error() == "list.yaml: the top level must be a mapping of sections, got a list");
  auto empty = Document::parse("", "empty.yaml");
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error() == "empty.yaml: the top level must be a mapping of sections, got nothing");
}

TEST_CASE("config: the first error wins", "[config]") {
  CHECK(error_of(with_line(2, "  max_speed: 9") + "bogus: 1\n") ==
        "test.yaml:2: key 'robot.max_speed' must be a number in [0, 0.5], got 9");
}

namespace {
struct Optional {
  double gain = 2.0;
  int64_t count = 5;
  bool enabled = true;
  std::string mode = "a";
  std::vector<double> weights;
  std::vector<std::string> names;
  RobotLimits robot;  // optional section
};
void read_section(Node& n, Optional& o) {
  o.gain = n.number_or("gain", o.gain, 0.0, 10.0);
  o.count = n.integer_or("count", o.count, 0, 100);
  o.enabled = n.boolean_or("enabled", o.enabled);
  o.mode = n.choice_or("mode", o.mode, {"a", "b"});
  if (n.has("weights")) o.weights = n.numbers("weights", 0.0, 1.0, 1, 3);
  if (n.has("names")) o.names = n.texts("names", 0, 2);
  n.section_or_default("robot", o.robot);
}
std::string optional_error(const std::string& text) {
  auto r = read_text<Optional>(text, "o.yaml");
  REQUIRE_FALSE(r.ok());
  return r.error();
}
}  // namespace

TEST_CASE("config: optional keys keep their defaults when absent, are checked when present", "[config]") {
  auto defaults = read_text<Optional>("{}", "o.yaml");
  REQUIRE(defaults.ok());
  CHECK(defaults->gain == 2.0);
  CHECK(defaults->count == 5);
  CHECK(defaults->enabled);
  CHECK(defaults->mode == "a");
  CHECK(defaults->robot.max_speed == RobotLimits{}.max_speed);

  auto set = read_text<Optional>(
      "gain: 3.5\ncount: 7\nenabled: false\nmode: b\nweights: [0.1, 0.9]\nnames: [x, y]\n"
      "robot: {max_speed: 0.2, max_turn_rate: 0.5, max_accel: 1, max_angular_accel: 1}\n",
      "o.yaml");
  REQUIRE(set.ok());
  CHECK(set->gain == 3.5);
  CHECK(set->count == 7);
  CHECK_FALSE(set->enabled);
  CHECK(set->mode == "b");
  CHECK(set->weights == std::vector<double>{0.1, 0.9});
  CHECK(set->names == std::vector<std::string>{"x", "y"});
  CHECK(set->robot.max_speed == 0.2);

  CHECK(optional_error("gain: 11\n") == "o.yaml:1: key 'gain' must be a number in [0, 10], got 11");
  CHECK(optional_error("count: many\n") == "o.yaml:1: key 'count' must be an integer in [0, 100], got 'many'");
  CHECK(optional_error("enabled: maybe\n") == "o.yaml:1: key 'enabled' must be true or false, got 'maybe'");
  CHECK(optional_error("mode: c\n") == "o.yaml:1: key 'mode' must be one of a, b, got 'c'");
  CHECK(optional_error("weights: [0.5, 2]\n") == "o.yaml:1: key 'weights[1]' must be a number in [0, 1], got 2");
  CHECK(optional_error("weights: []\n") ==
        "o.yaml:1: key 'weights' must be a list of 1 to 3 numbers in [0, 1], got a list");
  CHECK(optional_error("names: [a, [b]]\n") == "o.yaml:1: key 'names[1]' must be a string, got a list");
  CHECK(optional_error("robot: {max_speed: 0.2}\n") ==
        "o.yaml:1: missing key 'robot.max_turn_rate' (a number in [0, 1.2])");
  CHECK(optional_error("extra: 1\n") ==
        "o.yaml:1: unknown key 'extra' (known: gain, count, enabled, mode, weights, names, robot)");
}
