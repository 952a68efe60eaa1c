// picopilot_bench_bus: one-way latency of a LaserScan-sized message over the iceoryx bus. A
// publisher thread stamps CLOCK_MONOTONIC into the header and publishes at a fixed rate; a
// subscriber thread woken by its WaitSet takes each sample and records now - stamp. Reports
// p50/p99/p99.9/max in microseconds (exact, from every sample) and writes JSON with --json.
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "msgs/all.hpp"
#include "rt/bus.hpp"
#include "rt/clock.hpp"

using namespace pp;

namespace {

constexpr msgs::Topic<msgs::LaserScan> kBenchTopic{"bench/scan"};

struct Options {
  std::size_t samples = 5000;
  double rate_hz = 1000.0;
  bool in_place = true;  // publish_in_place (zero copy) or publish (copy into the chunk)
  bool realtime = true;
  rt::BusMode bus = rt::BusMode::embedded;
  std::string json;
};

void usage(FILE* out) {
  std::fprintf(out,
               "Usage: picopilot_bench_bus [--samples N] [--rate HZ] [--copy] [--no-realtime]\n"
               "                           [--bus embedded|external] [--json FILE]\n"
               "One-way latency of a %zu-byte LaserScan over iceoryx between two threads.\n"
               "  --samples N    messages to measure (default 5000)\n"
               "  --rate HZ      publishing rate (default 1000)\n"
               "  --copy         publish a copy instead of filling the loaned chunk in place\n"
               "  --no-realtime  do not ask for SCHED_FIFO (default: publisher 80, subscriber 81)\n"
               "  --bus MODE     embedded RouDi (default) or an external iox-roudi\n"
               "  --json FILE    also write the results as JSON\n",
               sizeof(msgs::LaserScan));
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
      o.samples = static_cast<std::size_t>(std::atol(v));
    } else if (a == "--rate") {
      const char* v = next();
      if (!v || !(std::atof(v) > 0 && std::atof(v) <= 100000)) return false;
      o.rate_hz = std::atof(v);
    } else if (a == "--copy") {
      o.in_place = false;
    } else if (a == "--no-realtime") {
      o.realtime = false;
    } else if (a == "--bus") {
      const char* v = next();
      const auto m = v ? rt::parse_bus_mode(v) : std::nullopt;
      if (!m) return false;
      o.bus = *m;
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

// SCHED_FIFO for the calling thread; false if refused.
bool make_realtime(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
}

double us(rt::Nanos ns) { return static_cast<double>(ns) / 1e3; }

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    usage(stderr);
    return 2;
  }
  auto bus = rt::Bus::start(o.bus, "picopilot_bench_bus");
  if (!bus) {
    std::fprintf(stderr, "picopilot_bench_bus: %s\n", bus.error().c_str());
    return 1;
  }
  const bool locked = o.realtime && mlockall(MCL_CURRENT | MCL_FUTURE) == 0;

  rt::Publisher<msgs::LaserScan> pub(**bus, kBenchTopic);
  rt::Subscriber<msgs::LaserScan> sub(**bus, kBenchTopic, rt::QueueKind::queued, 256);
  if (!rt::wait_subscribed({&sub}, 5000)) {
    std::fprintf(stderr, "picopilot_bench_bus: the subscriber did not connect\n");
    return 1;
  }

  std::vector<rt::Nanos> latency;
  latency.reserve(o.samples);
  std::atomic<bool> sub_ready{false}, done{false};
  std::atomic<bool> pub_rt{false}, sub_rt{false};
  uint64_t lost = 0;

  std::thread subscriber([&] {
    sub_rt = o.realtime && make_realtime(81);
    rt::WaitSet ws;
    sub.attach(ws);
    sub_ready = true;
    while (latency.size() < o.samples && !done.load()) {
      ws.timedWait(iox::units::Duration::fromMilliseconds(100));
      sub.drain([&](const msgs::LaserScan& s) {
        const rt::Nanos now = rt::monotonic_now();
        if (latency.size() < o.samples) latency.push_back(now - s.header.stamp_ns);
      });
    }
    lost = sub.missed();
  });
  std::thread publisher([&] {
    pub_rt = o.realtime && make_realtime(80);
    while (!sub_ready.load()) std::this_thread::yield();
    msgs::LaserScan scan;
    scan.count = msgs::LaserScan::kMaxBeams;
    for (uint32_t i = 0; i < scan.count; ++i) scan.ranges[i] = 1.0f + 0.001f * static_cast<float>(i);
    const rt::Nanos period = static_cast<rt::Nanos>(1e9 / o.rate_hz);
    rt::Nanos next = rt::monotonic_now() + period;
    for (std::size_t i = 0; i < o.samples + 16 && !done.load(); ++i) {
      rt::monotonic_clock().sleep_until(next);
      next += period;
      if (o.in_place) {
        pub.publish_in_place([&](msgs::LaserScan& s) {
          s.count = scan.count;
          std::memcpy(s.ranges, scan.ranges, sizeof scan.ranges);  // what a driver would write
          s.header.stamp_ns = rt::monotonic_now();
        });
      } else {
        scan.header.stamp_ns = rt::monotonic_now();
        pub.publish(scan);
      }
    }
  });
  publisher.join();
  done = true;
  subscriber.join();

  if (latency.empty()) {
    std::fprintf(stderr, "picopilot_bench_bus: no sample arrived\n");
    return 1;
  }
  std::vector<rt::Nanos> sorted = latency;
  std::sort(sorted.begin(), sorted.end());
  auto pct = [&](double p) {
    const auto idx = static_cast<std::size_t>(std::min<double>(
        static_cast<double>(sorted.size() - 1), std::ceil(p / 100.0 * sorted.size()) - 1));
    return sorted[idx];
  };
  double mean = 0;
  for (rt::Nanos v : sorted) mean += static_cast<double>(v);
  mean /= static_cast<double>(sorted.size());
  const char* sched = pub_rt && sub_rt ? "SCHED_FIFO" : "SCHED_OTHER";

  std::printf("bus latency, %zu-byte LaserScan, %s, %zu samples at %g Hz, %s%s, bus %s\n",
              sizeof(msgs::LaserScan), o.in_place ? "filled in place" : "copied", sorted.size(),
              o.rate_hz, sched, locked ? " + mlockall" : "", rt::to_string(o.bus));
  std::printf("  min %8.1f us\n  p50 %8.1f us\n  p99 %8.1f us\n  p99.9 %6.1f us\n  max %8.1f us\n"
              "  mean %7.1f us\n  lost %llu\n",
              us(sorted.front()), us(pct(50)), us(pct(99)), us(pct(99.9)), us(sorted.back()),
              mean / 1e3, static_cast<unsigned long long>(lost));

  if (!o.json.empty()) {
    nlohmann::json j = {
        {"benchmark", "bus_latency"},  {"message", "LaserScan"},
        {"bytes", sizeof(msgs::LaserScan)}, {"publish", o.in_place ? "in_place" : "copy"},
        {"samples", sorted.size()},    {"rate_hz", o.rate_hz},
        {"scheduling", sched},         {"mlockall", locked},
        {"bus", rt::to_string(o.bus)}, {"lost", lost},
        {"min_us", us(sorted.front())}, {"p50_us", us(pct(50))},
        {"p99_us", us(pct(99))},       {"p999_us", us(pct(99.9))},
        {"max_us", us(sorted.back())}, {"mean_us", mean / 1e3},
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
