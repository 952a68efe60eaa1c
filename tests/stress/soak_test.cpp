// Issue 7, soak: hospital missions back to back in one process on one bus, in lockstep, for well
// over 10 minutes simulated. After each mission every iceoryx chunk is back in its mempool; after
// the warm-up (two missions) the resident memory stays within 1 MB; the safety thread ran every
// one of its releases and missed no deadline. One progress line per mission.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "referee/report.hpp"
#include "stress_support.hpp"
#include "system/system.hpp"

using namespace pp;

TEST_CASE("soak: 6 full hospital missions back to back in lockstep on one bus (over 10 minutes simulated)") {
  constexpr int kMissions = 6;
  constexpr int kWarmup = 2;  // missions before the memory reference
  constexpr long kMaxGrowthKb = 1024;
  const double safety_period = static_cast<double>(system::TaskSpecs{}.safety.period);
  rt::Bus& bus = test::bus();
  const std::optional<uint64_t> baseline = bus.used_chunks();
  REQUIRE(baseline.has_value());

  double simulated_s = 0.0;
  long rss_warm_kb = 0, rss_kb = 0;
  for (int mission = 1; mission <= kMissions; ++mission) {
    const uint64_t seed = static_cast<uint64_t>(mission);
    test::Loaded run = test::load_shipped("hospital_full.yaml", [&](scenario::Scenario& s) { s.seed = seed; });
    system::RunOptions options;
    options.quiet = true;
    uint64_t peak_chunks = 0;
    int looks = 0;
    options.on_watch = [&](double) {
      if (++looks % 10 == 0) peak_chunks = std::max(peak_chunks, bus.used_chunks().value_or(0));
    };
    uint64_t timer_cycles = 0, misses = 0, skipped = 0;
    options.on_stopped = [&](const std::vector<const rt::Task*>& tasks) {
      const rt::TaskStats& s = test::task_named(tasks, "safety").stats();
      timer_cycles = s.timer_cycles.load();
      misses = s.deadline_misses.load();
      skipped = s.skipped_cycles.load();
    };
    auto report = system::run_scenario(bus, run.scenario, run.map, {}, options);
    INFO("mission " << mission << ": " << report.error());
    REQUIRE(report.ok());
    const referee::Report& r = *report;
    const uint64_t chunks = bus.used_chunks().value_or(~uint64_t{0});
    rss_kb = test::rss_kb();
    if (mission == kWarmup) rss_warm_kb = rss_kb;
    simulated_s += r.sim_time_s;
    std::printf(
        "soak mission %d/%d seed %llu: %s, %.1f s simulated (total %.1f s), wall %.1f s, "
        "RSS %ld kB%s, chunks %llu in use (baseline %llu, peak %llu during the run), "
        "safety %llu timer cycles, %llu misses, %llu skipped\n",
        mission, kMissions, static_cast<unsigned long long>(seed), r.success ? "success" : "FAILED", r.sim_time_s,
        simulated_s, r.wall_time_s, rss_kb,
        mission > kWarmup ? (" (" + std::to_string(rss_kb - rss_warm_kb) + " kB since mission 2)").c_str() : "",
        static_cast<unsigned long long>(chunks), static_cast<unsigned long long>(*baseline),
        static_cast<unsigned long long>(peak_chunks), static_cast<unsigned long long>(timer_cycles),
        static_cast<unsigned long long>(misses), static_cast<unsigned long long>(skipped));
    std::fflush(stdout);

    std::string failures;
    for (const std::string& f : r.failures) failures += "\n  " + f;
    INFO("mission " << mission << " seed " << seed << failures);
    CHECK(r.success);
    CHECK(r.collisions == 0);
    CHECK(peak_chunks > *baseline);  // the count sees the run's chunks, so its return means something
    CHECK(chunks == *baseline);
    CHECK(misses == 0);
    CHECK(skipped == 0);
    // Every release from 0 to the end of the run, both included: the thread never stopped.
    CHECK(timer_cycles == static_cast<uint64_t>(std::llround(r.sim_time_s * 1e9 / safety_period)) + 1);
  }
  INFO("RSS after mission " << kWarmup << ": " << rss_warm_kb << " kB, after mission " << kMissions << ": " << rss_kb
                            << " kB");
  CHECK(simulated_s >= 600.0);
  CHECK(rss_kb - rss_warm_kb <= kMaxGrowthKb);
}
