// The list of sections and tasks picopilot reads, and the conversion to rt::TaskSpec.
#include "app/app_config.hpp"

#include <cstdio>

#include "app/config_sections.hpp"
#include "app/data_paths.hpp"

namespace pp::app {

namespace {

// `picopilot demo`'s own tasks, beside the controller's (system::TaskSpecs).
std::vector<rt::TaskSpec> demo_task_specs() {
  return {{"demo_scan", rt::kNanosPerSecond / 30, rt::from_millis(10), 80},
          {"demo_fast", rt::from_millis(10), rt::from_millis(5), 85},
          {"demo_consume", rt::from_millis(100), rt::from_millis(20), 70}};
}

config::ThreadParams thread_params(const rt::TaskSpec& t) {
  config::ThreadParams p;
  p.period_ms = static_cast<double>(t.period) / 1e6;
  p.deadline_ms = static_cast<double>(t.deadline) / 1e6;
  p.priority = t.priority;
  p.cpu = t.cpu;
  p.stack_kb = static_cast<int>(t.stack_bytes / 1024);
  return p;
}

}  // namespace

const std::vector<std::string>& thread_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const rt::TaskSpec& t : demo_task_specs()) n.push_back(t.name);
    system::TaskSpecs specs;
    for (const rt::TaskSpec* t : specs.all()) n.push_back(t->name);
    return n;
  }();
  return names;
}

config::ThreadsConfig default_threads() {
  config::ThreadsConfig threads;
  for (const rt::TaskSpec& t : demo_task_specs()) threads.tasks.emplace_back(t.name, thread_params(t));
  system::TaskSpecs specs;
  for (const rt::TaskSpec* t : specs.all()) threads.tasks.emplace_back(t->name, thread_params(*t));
  return threads;
}

void read_section(config::Node& root, AppConfig& c) {
  root.section("robot", c.robot);
  root.section("threads", c.threads);
  root.section("base", c.base);
  root.section("bus", c.bus);
  root.section("health", c.health);
  root.section("safety", c.safety);
  root.section("sim", c.sim);
  root.section("localization", c.localization);
  root.section("escape", c.escape);
  config::Node sensing = root.child("sensing");
  if (sensing.ok()) {
    sensing.section("scan", c.scan);
    sensing.section("odometry", c.odometry);
  }
  root.section("obstacles", c.tracker);
  root.section("planning", c.planning);
  root.section("control", c.control);
  root.section("hospital", c.hospital);
  c.safety.max_speed = c.robot.max_speed;
  c.safety.max_turn = c.robot.max_turn_rate;
  c.safety.max_accel = c.robot.max_accel;
  c.safety.max_angular_accel = c.robot.max_angular_accel;
}

Result<AppConfig> load_app_config(const std::string& path) { return config::read_file<AppConfig>(path); }

std::string default_config_path() { return config_dir() + "/picopilot.yaml"; }

rt::TaskSpec task_spec(const AppConfig& config, const std::string& name) {
  const config::ThreadParams* p = config.threads.find(name);
  const config::ThreadParams d{};
  if (p == nullptr) p = &d;
  rt::TaskSpec spec;
  spec.name = name;
  spec.period = rt::from_millis(p->period_ms);
  spec.deadline = rt::from_millis(p->deadline_ms);
  spec.priority = p->priority;
  spec.cpu = p->cpu;
  spec.stack_bytes = static_cast<std::size_t>(p->stack_kb) * 1024;
  return spec;
}

std::optional<Error> check_grids(const map::Map& map, const system::Parameters& p) {
  if (map.points.empty()) return std::nullopt;
  const double w = map.bounds.max_x - map.bounds.min_x, h = map.bounds.max_y - map.bounds.min_y;
  struct Grid {
    const char* key;
    double resolution, padding;
  };
  const Grid grids[] = {
      {"localization.field_resolution", p.localization.field_resolution, p.localization.field_padding},
      {"obstacles.grid_resolution", p.tracker.grid_resolution, p.tracker.grid_padding},
      {"planning.resolution", p.planning.resolution, 0.5}};
  for (const Grid& g : grids) {
    const double cells = ((w + 2.0 * g.padding) / g.resolution + 2.0) * ((h + 2.0 * g.padding) / g.resolution + 2.0);
    if (cells > kMaxGridCells) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "%s %g m on %s (%.0f x %.0f m) makes a grid of %.2g cells, more than %.2g: "
                    "use a coarser resolution for a map this large",
                    g.key, g.resolution, map.source.c_str(), w, h, cells, kMaxGridCells);
      return Error{text};
    }
  }
  return std::nullopt;
}

system::Parameters system_parameters(const AppConfig& config) {
  system::Parameters p;
  for (rt::TaskSpec* t : p.tasks.all()) *t = task_spec(config, t->name);
  p.safety = config.safety;
  p.sim = config.sim;
  p.localization = config.localization;
  p.escape = config.escape;
  p.scan = config.scan;
  p.odometry = config.odometry;
  p.tracker = config.tracker;
  p.planning = config.planning;
  p.control = config.control;
  p.hospital = config.hospital;
  return p;
}

}  // namespace pp::app
