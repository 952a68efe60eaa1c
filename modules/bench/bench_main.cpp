// picopilot-bench [all|bus|loop|e2e|modules]: the latency benchmarks, a program of their own so
// the shipped picopilot carries none of their code. Prints a table per section as it finishes,
// writes the JSON document and one histogram PNG per section. `picopilot-bench peer ...` is the
// echoing process of the bus ping-pong, started by the benchmark itself.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/app_config.hpp"
#include "app/cli.hpp"
#include "app/run_common.hpp"
#include "bench/bus_cases.hpp"
#include "bench/bus_latency.hpp"
#include "bench/bus_pingpong.hpp"
#include "bench/e2e_latency.hpp"
#include "bench/loop_latency.hpp"
#include "bench/module_cycles.hpp"
#include "bench/report.hpp"
#include "ros_link/robot_profile.hpp"
#include "rt/bus.hpp"
#include "rt/cpu_dma_latency.hpp"
#include "rt/log.hpp"

namespace pp::app {
namespace {

int usage(const std::string& message) {
  std::fprintf(stderr, "picopilot-bench: %s (see picopilot-bench --help)\n", message.c_str());
  return kExitUsage;
}

// Long on purpose: the command's whole flow (options, bus, each chosen section, the JSON and the
// plots) in the order it runs; each step is a call, and splitting would pass a dozen locals on.
// NOLINTNEXTLINE(readability-function-size)
int run_bench(const Args& args) {
  const std::vector<std::string> known = {"all", "bus", "loop", "e2e", "modules"};
  std::set<std::string> chosen;
  for (const std::string& p : args.positionals()) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      return usage("unknown benchmark '" + p + "' (all, bus, loop, e2e or modules)");
    }
    chosen.insert(p);
  }
  if (chosen.empty() || chosen.count("all")) chosen = {"bus", "loop", "e2e", "modules"};

  auto samples = args.number("--samples", 0, 1, 1e7);
  auto rate = args.number("--rate", 1000, 1, 100000);
  auto priority = args.number("--priority", 80, 1, 98);
  auto dma_latency = args.number("--dma-latency", 0, -1, 100000);
  if (!dma_latency) return usage(dma_latency.error());
  if (!samples) return usage(samples.error());
  if (!rate) return usage(rate.error());
  if (!priority) return usage(priority.error());
  const bool given_samples = args.value("--samples").has_value();
  const auto n = static_cast<std::size_t>(*samples);
  const bool realtime = !args.flag("--no-realtime");
  const bool quiet = args.flag("--quiet");
  const std::string out_dir = args.value_or("--out", "out/bench");
  const std::string json_path = args.value_or("--json", out_dir + "/bench.json");

  // The configuration gives the e2e run its parameters and the bus its default mode; the loop and
  // module benchmarks need none of it.
  system::Parameters parameters;
  std::optional<rt::BusMode> mode = rt::parse_bus_mode(args.value_or("--bus", "embedded"));
  std::optional<ros_link::RobotProfile> ros;
  if (args.value_or("--base", "sim") == "ros" && !chosen.count("e2e")) return usage("--base ros is for e2e");
  if (chosen.count("e2e") || (chosen.count("bus") && !args.value("--bus"))) {
    const std::string config_path = args.value_or("--config", default_config_path());
    auto config = load_app_config(config_path);
    if (!config) {
      std::fprintf(stderr, "picopilot: %s\n", config.error().c_str());
      return kExitUsage;
    }
    mode = rt::parse_bus_mode(args.value_or("--bus", config->bus.mode));
    parameters = system_parameters(*config);
    if (args.value_or("--base", "sim") == "ros") {
      auto robot = ros_link::load_robot_profile(robot_profile_path(args, config_path, config->base.robot));
      if (!robot) return usage(robot.error());
      ros = *robot;
    }
  }

  // The e2e pipeline's scenario and map, loaded first so a bad file fails before anything runs.
  std::optional<scenario::Scenario> scenario;
  std::optional<map::Map> map;
  if (chosen.count("e2e") && !args.flag("--no-pipeline")) {
    const std::string path = args.value_or("--scenario", maps_dir() + "/scenarios/hospital_demo.yaml");
    auto s = load_scenario_arg(args, path);
    if (!s) {
      std::fprintf(stderr, "picopilot: %s\n", s.error().c_str());
      return kExitUsage;
    }
    auto m = map::load_map(s->map_path, s->map_side_path);
    if (!m) {
      std::fprintf(stderr, "picopilot: %s\n", m.error().c_str());
      return kExitUsage;
    }
    scenario = std::move(*s);
    map = std::move(*m);
  }

  const nlohmann::json machine = bench::machine_info();
  std::printf(
      "picopilot-bench: %s; %d CPUs, %s, %s, %s\n",
      [&] {
        std::string list;
        for (const char* k : {"bus", "loop", "e2e", "modules"}) {
          if (chosen.count(k)) list += (list.empty() ? "" : " ") + std::string(k);
        }
        return list;
      }()
          .c_str(),
      machine["nproc"].get<int>(), machine["cpu_model"].get<std::string>().c_str(),
      machine["kernel"].get<std::string>().c_str(), machine["date"].get<std::string>().c_str());
  std::fflush(stdout);
  const bench::Progress progress = [quiet](const std::string& line) {
    if (quiet) return;
    std::fprintf(stderr, "  ... %s\n", line.c_str());
    std::fflush(stderr);
  };

  rt::Logger::global().start();
  std::unique_ptr<rt::Bus> bus;
  if (chosen.count("bus") || chosen.count("e2e")) {
    // The bus cases' megabyte payloads need pools of their own, for this run's RouDi only.
    auto started = rt::Bus::start(*mode, "picopilot_bench",
                                  chosen.count("bus") ? bench::bench_mempools() : std::vector<rt::MemPool>{});
    if (!started) {
      std::fprintf(stderr, "picopilot: %s\n", started.error().c_str());
      rt::Logger::global().stop();
      return kExitFailure;
    }
    bus = std::move(*started);
  }

  // As cyclictest does, the CPUs stay out of deep idle states while the benchmarks run.
  const rt::CpuDmaLatency dma(realtime ? static_cast<int32_t>(*dma_latency) : -1);
  std::vector<bench::Section> sections;
  auto finish = [&](bench::Section s) {
    s.info["cpu_dma_latency_us"] = dma.held() ? nlohmann::json(dma.value()) : nlohmann::json("not held");
    if (!dma.error().empty()) s.notes.push_back("/dev/cpu_dma_latency not held: " + dma.error());
    bench::print_section(stdout, s);
    sections.push_back(std::move(s));
  };
  if (chosen.count("bus")) {
    bench::BusOptions o;
    if (given_samples) o.samples = n;
    o.rate_hz = *rate;
    o.in_place = !args.flag("--copy");
    o.realtime = realtime;
    o.priority = static_cast<int>(*priority);
    if (given_samples) o.case_samples = n;
    finish(bench::run_bus(*bus, o, progress));
  }
  if (chosen.count("loop")) {
    bench::LoopOptions o;
    if (given_samples) o.cycles = n;
    o.priority = static_cast<int>(*priority);
    o.realtime = realtime;
    o.cyclictest = !args.flag("--no-cyclictest");
    o.cyclictest_path = args.value_or("--cyclictest", o.cyclictest_path);
    finish(bench::run_loop(o, progress));
  }
  if (chosen.count("e2e")) {
    bench::E2eOptions o;
    if (given_samples) o.samples = n;
    o.realtime = realtime;
    o.pipeline = scenario.has_value();
    o.ros = ros;
    o.ros_scenario = maps_dir() + "/scenarios/drive_open.yaml";
    const scenario::Scenario none;
    const map::Map no_map;
    bench::Section s = bench::run_e2e(*bus, scenario ? *scenario : none, map ? *map : no_map, parameters, o, progress);
    if (!o.pipeline) s.notes.push_back("pipeline not run (--no-pipeline)");
    finish(std::move(s));
  }
  if (chosen.count("modules")) {
    bench::ModuleOptions o;
    if (given_samples) o.samples = n;
    o.plan_repetitions = given_samples ? std::max(1, static_cast<int>(n / 100)) : 20;
    o.realtime = realtime;
    o.hospital_map = maps_dir() + "/hospital.json";
    o.hospital_grid_map = maps_dir() + "/hospital_grid.yaml";
    o.hospital_grid_side = maps_dir() + "/hospital_grid.side.yaml";
    finish(bench::run_modules(o, progress));
  }
  bus.reset();
  rt::Logger::global().stop();

  int status = kExitOk;
  std::printf("\n");
  for (const bench::Section& s : sections) {
    auto png = bench::write_plot(s, out_dir);
    if (png) {
      std::printf("plot: %s\n", png->c_str());
    } else {
      std::fprintf(stderr, "picopilot-bench: %s\n", png.error().c_str());
      status = kExitFailure;
    }
  }
  nlohmann::json doc = bench::to_json(sections, args.flag("--with-samples"));
  doc["command"] = "picopilot-bench";
  std::error_code ec;
  const auto parent = std::filesystem::path(json_path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  std::ofstream out(json_path);
  out << doc.dump(2) << "\n";
  if (!out) {
    std::fprintf(stderr, "picopilot-bench: cannot write %s\n", json_path.c_str());
    return kExitFailure;
  }
  std::printf("json: %s\n", json_path.c_str());
  return status;
}

const Command kBench{
    "picopilot-bench",
    "latency benchmarks: bus, 1 kHz loop, scan to command, module compute times",
    "Runs the named benchmarks (default all) and prints a table per benchmark: count, p50, p99,\n"
    "p99.9 and max. Writes the JSON document (--json, default DIR/bench.json) and one histogram\n"
    "plot per benchmark (DIR/bench_<name>.png, DIR from --out). Benchmarks report; the exit\n"
    "status is 0 unless the bus cannot start or an output cannot be written.\n"
    "  bus      one-way latency of a LaserScan between two threads over iceoryx, then over a Unix\n"
    "           domain socket and a POSIX message queue carrying the same bytes; the ratios\n"
    "           UDS/iceoryx and mqueue/iceoryx (default 5000 samples each at 1000 Hz); then the\n"
    "           cases where they differ, each for the three: payloads of 1 kB, 4 kB, 64 kB, 1 MB\n"
    "           and 4 MB, one 1 MB publisher to 4 and to 8 subscribers, and a 4 kB ping-pong with\n"
    "           another process (`picopilot-bench peer`), busy polling and blocking (about 2 min)\n"
    "  loop     wake-up latency of a 1 kHz task on the RealtimeExecutor, then of cyclictest\n"
    "           (rt-tests) at the same priority and interval, and the ratio of their p99s\n"
    "           (default 10000 cycles each, about 20 s)\n"
    "  e2e      scan published -> gated base/cmd: the SafetyNode alone on the bus (100 Hz),\n"
    "           the safety monitor in process, and the whole pipeline in real time on the\n"
    "           scenario (default 600 scans: 6 s and 20 s); with --base ros also the reflex over\n"
    "           ROS: /pico/laser published by `picopilot ros-sim` (started here, on the ROS master\n"
    "           at ROS_MASTER_URI) -> ROS base -> safety monitor -> the Twist ros-sim receives\n"
    "  modules  compute time of a localization update, a global plan, a local planner cycle\n"
    "           and a safety cycle (default 2000 samples per case, the safety cycle 10 times\n"
    "           that, 20 plans per place pair; about 15 s)\n"
    "Threads ask for SCHED_FIFO and mlockall; where refused, they fall back to SCHED_OTHER and\n"
    "the output says so. Progress lines go to stderr. Starts an embedded RouDi for bus and e2e\n"
    "(use --bus external with a running iox-roudi). The configuration is read only by e2e (the\n"
    "run's parameters) and by bus without --bus (its bus.mode).",
    {
        {"--samples",
         "N",
         "samples per benchmark instead of each one's default (bus and modules: N per case, N/100 plans per pair)",
         {}},
        {"--out", "DIR", "where the plots (and by default the JSON) go (default out/bench)", {}},
        {"--json", "F", "write the JSON document to F (default DIR/bench.json)", {}},
        {"--with-samples", "", "also put every sample into the JSON", {}},
        {"--rate", "HZ", "bus: messages per second (default 1000)", {}},
        {"--copy", "", "bus: iceoryx publishes a copy instead of filling the loaned chunk", {}},
        {"--priority", "P", "SCHED_FIFO priority of the bus sender (receiver P+1) and of the loop (default 80)", {}},
        {"--no-realtime",
         "",
         "our benchmark threads stay SCHED_OTHER (cyclictest and the e2e pipeline's nodes still ask)",
         {}},
        {"--dma-latency", "US", "hold /dev/cpu_dma_latency at US while running (default 0; -1: leave it)", {}},
        {"--no-cyclictest", "", "loop: measure only picopilot's thread", {}},
        {"--cyclictest", "PATH", "loop: the cyclictest to run (default /usr/bin/cyclictest)", {}},
        {"--scenario", "F", "e2e: the pipeline's scenario (default maps/scenarios/hospital_demo.yaml)", {}},
        {"--no-pipeline", "", "e2e: only the safety reflex and the in-process reaction", {}},
        {"--base", "B", "e2e: ros adds the reflex over ROS (needs a ROS master); sim: not (default)", {"sim", "ros"}},
        {"--robot", "F", "e2e --base ros: the robot profile (default base.robot, config/robots/pico.yaml)", {}},
        {"--quiet", "", "no progress lines", {}},
    },
    "[all|bus|loop|e2e|modules]...",
    run_bench,
};

}  // namespace
}  // namespace pp::app

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "peer") {
    return pp::bench::run_pingpong_peer(std::vector<std::string>(argv + 2, argv + argc));
  }
  return pp::app::run_single(pp::app::kBench, argc, argv);
}
