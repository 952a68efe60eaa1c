// The list of sections and tasks picopilot reads, and the conversion to rt::TaskSpec.
#include "app/app_config.hpp"

#include <sys/stat.h>

namespace pp::app {

const std::vector<std::string>& thread_names() {
  static const std::vector<std::string> names = {"demo_scan", "demo_fast", "demo_consume", "health"};
  return names;
}

void read_section(config::Node& root, AppConfig& c) {
  root.section("robot", c.robot);
  root.section("threads", c.threads);
  root.section("bus", c.bus);
  root.section("health", c.health);
}

Result<AppConfig> load_app_config(const std::string& path) {
  return config::read_file<AppConfig>(path);
}

std::string default_config_path() {
  const std::string local = "config/picopilot.yaml";
  struct stat st {};
  if (::stat(local.c_str(), &st) == 0) return local;
  return std::string(PICOPILOT_SOURCE_DIR) + "/" + local;
}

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

}  // namespace pp::app
