// picopilot_bench_control: One local planner cycle in closed loop, and in a corridor 8 cm wider
// than the body. Prints the table; the measurement is bench::run_control_cycle in modules/bench,
// shared with `picopilot-bench modules`. Reports, never fails.
//   picopilot_bench_control [SAMPLES]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/module_cycles.hpp"
#include "bench/report.hpp"

int main(int argc, char** argv) {
  pp::bench::ModuleOptions o;
  if (argc > 1) o.samples = static_cast<std::size_t>(std::max(1L, std::atol(argv[1])));
  o.hospital_map = std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json";
  pp::bench::print_section(stdout, pp::bench::run_control_cycle(o));
  return 0;
}
