// picopilot_bench_bus: one-way latency of a LaserScan over the iceoryx bus between two threads
// (the measurement is bench::run_iceoryx in modules/bench, shared with `picopilot-bench bus`,
// which also compares a Unix domain socket and a POSIX message queue). Reports
// p50/p99/p99.9/max in microseconds (exact, from every sample) and writes JSON with --json.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/bus_latency.hpp"

using namespace pp;

namespace {

struct Options {
  bench::BusOptions bus;
  rt::BusMode mode = rt::BusMode::embedded;
  std::string json;
};

void usage(FILE* out) {
  std::fprintf(out,
               "Usage: picopilot_bench_bus [--samples N] [--rate HZ] [--copy] [--no-realtime]\n"
               "                           [--bus embedded|external] [--json FILE]\n"
               "One-way latency of a %zu-byte LaserScan over iceoryx between two threads.\n"
               "(picopilot-bench bus also runs a Unix domain socket and a POSIX message queue.)\n"
               "  --samples N    messages to measure (default 5000)\n"
               "  --rate HZ      publishing rate (default 1000)\n"
               "  --copy         publish a copy instead of filling the loaned chunk in place\n"
               "  --no-realtime  do not ask for SCHED_FIFO (default: publisher 80, subscriber 81)\n"
               "  --bus MODE     embedded RouDi (default) or an external iox-roudi\n"
               "  --json FILE    also write the results as JSON\n",
               bench::scan_bytes());
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      std::exit(0);
    } else if (a == "--samples") {
      const char* v = next();
      if (!v || std::atol(v) <= 0) return false;
      o.bus.samples = static_cast<std::size_t>(std::atol(v));
    } else if (a == "--rate") {
      const char* v = next();
      if (!v || !(std::atof(v) > 0 && std::atof(v) <= 100000)) return false;
      o.bus.rate_hz = std::atof(v);
    } else if (a == "--copy") {
      o.bus.in_place = false;
    } else if (a == "--no-realtime") {
      o.bus.realtime = false;
    } else if (a == "--bus") {
      const char* v = next();
      const auto m = v ? rt::parse_bus_mode(v) : std::nullopt;
      if (!m) return false;
      o.mode = *m;
    } else if (a == "--json") {
      const char* v = next();
      if (!v) return false;
      o.json = v;
    } else {
      return false;
    }
  }
  return true;
}

int run(const Options& o) {
  auto bus = rt::Bus::start(o.mode, "picopilot_bench_bus");
  if (!bus) {
    std::fprintf(stderr, "picopilot_bench_bus: %s\n", bus.error().c_str());
    return 1;
  }
  const bench::TransportRun run = bench::run_iceoryx(**bus, o.bus, nullptr);
  const bench::Summary& m = run.latency.summary;
  if (m.n == 0) {
    std::fprintf(stderr, "picopilot_bench_bus: no sample arrived%s%s\n", run.error.empty() ? "" : ": ",
                 run.error.c_str());
    return 1;
  }
  const bool fifo = run.sender_fifo && run.receiver_fifo;
  const char* sched = fifo ? "SCHED_FIFO" : "SCHED_OTHER";
  std::printf("bus latency, %zu-byte LaserScan, %s, %zu samples at %g Hz, %s%s, bus %s\n", bench::scan_bytes(),
              o.bus.in_place ? "filled in place" : "copied", m.n, o.bus.rate_hz, sched,
              o.bus.realtime && !fifo ? " (SCHED_FIFO refused: fell back)" : "", rt::to_string(o.mode));
  std::printf(
      "  min %8.1f us\n  p50 %8.1f us\n  p99 %8.1f us\n  p99.9 %6.1f us\n  max %8.1f us\n"
      "  mean %7.1f us\n  lost %llu\n",
      m.min, m.p50, m.p99, m.p999, m.max, m.mean, static_cast<unsigned long long>(run.lost));
  if (!o.json.empty()) {
    nlohmann::json j = {
        {"benchmark", "bus_latency"},
        {"message", "LaserScan"},
        {"bytes", bench::scan_bytes()},
        {"publish", o.bus.in_place ? "in_place" : "copy"},
        {"samples", m.n},
        {"rate_hz", o.bus.rate_hz},
        {"scheduling", sched},
        {"bus", rt::to_string(o.mode)},
        {"lost", run.lost},
        {"min_us", m.min},
        {"p50_us", m.p50},
        {"p99_us", m.p99},
        {"p999_us", m.p999},
        {"max_us", m.max},
        {"mean_us", m.mean},
    };
    std::ofstream out(o.json);
    out << j.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "picopilot_bench_bus: cannot write %s\n", o.json.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    usage(stderr);
    return 2;
  }
  try {
    return run(o);
  } catch (const std::exception& e) {  // the JSON document's (start-up and reporting only)
    std::fprintf(stderr, "picopilot_bench_bus: %s\n", e.what());
    return 1;
  }
}
