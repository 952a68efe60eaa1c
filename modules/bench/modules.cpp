// The four module benchmarks as one section of `picopilot-bench`.
#include "bench/module_cycles.hpp"
#include "bench/realtime.hpp"

namespace pp::bench {

Section run_modules(const ModuleOptions& o, const Progress& progress) {
  Section all;
  all.name = "modules";
  all.title = "modules: compute time per cycle (in process, no bus; wall time unless marked cpu time)";
  const ScopedRealtime rt(o.realtime, o.priority);
  const std::string sched = sched_text(o.realtime, rt.granted(), o.priority);
  all.title += ", " + sched;
  all.info["scheduling"] = sched;
  if (o.realtime && !rt.granted()) all.notes.push_back("SCHED_FIFO refused: measured on SCHED_OTHER (fell back)");
  using Runner = Section (*)(const ModuleOptions&);
  const std::pair<const char*, Runner> runners[] = {{"localization", run_localization_cycle},
                                                    {"planning", run_planning_cycle},
                                                    {"control", run_control_cycle},
                                                    {"safety", run_safety_cycle}};
  for (const auto& [name, run] : runners) {
    if (progress) progress(std::string("modules: ") + name);
    Section s = run(o);
    for (Series& series : s.series) {
      series.key = s.name + "_" + series.key;
      all.series.push_back(std::move(series));
    }
    for (const std::string& n : s.notes) all.notes.push_back(s.name + ": " + n);
    all.info[s.name] = s.info;
  }
  all.info["samples"] = o.samples;
  return all;
}

}  // namespace pp::bench
