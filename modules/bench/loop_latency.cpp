// One FunctionTask on a RealtimeExecutor, then cyclictest, in rounds; both report microseconds.
#include "bench/loop_latency.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include "bench/cyclictest.hpp"
#include "bench/realtime.hpp"
#include "rt/executor.hpp"
#include "rt/task.hpp"

namespace pp::bench {

namespace {
constexpr uint64_t kWarmup = 100;

struct OurRound {
  rt::SchedMode mode = rt::SchedMode::not_started;
  bool degraded = false;
  uint64_t skipped = 0, misses = 0;
};

// `cycles` measured cycles of a 1-task executor after kWarmup; its wake-up histogram merged into h.
OurRound run_ours(const LoopOptions& o, std::size_t cycles, rt::Histogram& h, std::vector<std::string>& warnings,
                  const Progress& progress) {
  rt::RtPolicy policy;
  policy.realtime = o.realtime;
  policy.warn = [&](const std::string& w) {
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  };
  rt::RealtimeExecutor executor(policy);
  rt::TaskSpec spec;
  spec.name = "bench_loop";
  spec.period = o.period_us * rt::kNanosPerMicro;
  spec.deadline = spec.period;
  spec.priority = o.priority;
  std::atomic<uint64_t> count{0};
  const uint64_t last = cycles + kWarmup - 1;  // the warm-up's last cycle is measured too
  rt::FunctionTask* self = nullptr;
  rt::FunctionTask task(spec, [&](rt::Nanos) {
    const uint64_t k = count.fetch_add(1, std::memory_order_relaxed) + 1;
    if (k == kWarmup) self->stats().wakeup.reset();
    if (k >= last) executor.request_stop();
  });
  self = &task;
  executor.add(task);
  std::atomic<bool> finished{false};
  std::thread runner([&] {
    executor.run();
    finished = true;
  });
  auto shown = std::chrono::steady_clock::now();
  while (!finished.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (progress && std::chrono::steady_clock::now() - shown >= std::chrono::seconds(2)) {
      shown = std::chrono::steady_clock::now();
      progress("loop: " + std::to_string(count.load()) + "/" + std::to_string(last) + " cycles");
    }
  }
  runner.join();
  h.merge(task.stats().wakeup);
  return {task.stats().sched.load(), executor.degraded(), task.stats().skipped_cycles.load(),
          task.stats().deadline_misses.load()};
}
}  // namespace

Series series_from_histogram(std::string key, std::string label, const rt::Histogram& h) {
  Series s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.note = "rt histogram, 3.1 %";
  for (std::size_t b = 0; b < rt::Histogram::kBuckets; ++b) {
    const uint64_t n = h.bucket_count(b);
    if (n == 0) continue;
    s.bins.push_back(
        {rt::to_micros(rt::Histogram::bucket_lower(b)), rt::to_micros(rt::Histogram::bucket_upper(b) + 1), n});
  }
  s.overflow = 0;  // values above the histogram's 10 s sit in its last bucket
  s.summary.n = h.count();
  s.summary.min = rt::to_micros(h.min());
  s.summary.max = rt::to_micros(h.max());
  s.summary.mean = h.mean() / 1e3;
  s.summary.p50 = rt::to_micros(h.percentile(50.0));
  s.summary.p99 = rt::to_micros(h.percentile(99.0));
  s.summary.p999 = rt::to_micros(h.percentile(99.9));
  return s;
}

// Long on purpose, as every benchmark runner here: set up, measure and report in the order they
// run, so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
Section run_loop(const LoopOptions& o, const Progress& progress) {
  Section s;
  s.name = "loop";
  s.same_axis = true;
  s.title = "loop: wake-up latency of a periodic thread, " + std::to_string(o.period_us) + " us period";
  // Rounds, ours and cyclictest in turn, so a change in the machine's load falls on both alike.
  const std::size_t rounds = o.cycles >= 2000 ? 5 : 1;
  s.info = {{"period_us", o.period_us},
            {"priority", o.priority},
            {"cycles", o.cycles},
            {"warmup_per_round", kWarmup},
            {"rounds", rounds}};

  CyclictestOptions c;
  c.path = o.cyclictest_path;
  c.priority = o.priority;
  c.interval_us = o.period_us;
  bool cyclictest = o.cyclictest;
  std::string cyclictest_error;
  std::map<long long, uint64_t> ct_counts;  // us -> count
  uint64_t ct_overflows = 0, ct_total = 0;
  double ct_min = 1e300, ct_max = 0.0, ct_sum = 0.0;

  rt::Histogram ours;
  std::vector<std::string> warnings;
  OurRound our_round;
  uint64_t skipped = 0, misses = 0;
  std::size_t done = 0;
  for (std::size_t r = 0; r < rounds; ++r) {
    const std::size_t cycles = (o.cycles - done) / (rounds - r);
    done += cycles;
    if (progress)
      progress("loop: round " + std::to_string(r + 1) + "/" + std::to_string(rounds) + ": RealtimeExecutor task, " +
               std::to_string(cycles) + " cycles");
    const OurRound round = run_ours(o, cycles, ours, warnings, progress);
    if (r == 0 || round.mode != rt::SchedMode::fifo) our_round = round;
    skipped += round.skipped;
    misses += round.misses;
    if (!cyclictest) continue;
    c.loops = cycles;
    if (progress)
      progress("loop: round " + std::to_string(r + 1) + "/" + std::to_string(rounds) + ": " + cyclictest_command(c));
    auto ct = run_cyclictest(c);
    if (!ct) {
      cyclictest = false;
      cyclictest_error = ct.error();
      continue;
    }
    for (const Bin& b : ct->bins) ct_counts[static_cast<long long>(b.lower)] += b.count;
    ct_overflows += ct->overflows;
    ct_total += ct->total;
    ct_min = std::min(ct_min, ct->min_us);
    ct_max = std::max(ct_max, ct->max_us);
    ct_sum += ct->avg_us * static_cast<double>(ct->total);
  }

  s.series.push_back(series_from_histogram("rt_executor", "RealtimeExecutor 1 kHz task (rt/)", ours));
  s.title += ", ours " + sched_text(o.realtime, our_round.mode == rt::SchedMode::fifo, o.priority) +
             (o.cyclictest ? ", cyclictest SCHED_FIFO " + std::to_string(o.priority) : "");
  s.info["rt_executor_sched"] = rt::to_string(our_round.mode);
  s.info["rt_executor_degraded"] = our_round.degraded;
  s.info["rt_executor_skipped_cycles"] = skipped;
  s.info["rt_executor_deadline_misses"] = misses;
  for (const std::string& w : warnings) s.notes.push_back("executor: " + w);
  if (our_round.mode == rt::SchedMode::degraded) {
    s.notes.push_back("our thread fell back to SCHED_OTHER (SCHED_FIFO refused)");
  }
  if (our_round.mode == rt::SchedMode::other) s.notes.push_back("our thread ran on SCHED_OTHER (real time not asked)");

  c.loops = o.cycles / rounds;
  s.info["cyclictest_command"] = cyclictest_command(c) + (rounds > 1 ? " (per round)" : "");
  if (!o.cyclictest) {
    s.notes.push_back("cyclictest not run (--no-cyclictest)");
    return s;
  }
  if (!cyclictest_error.empty()) {
    s.notes.push_back("cyclictest: " + cyclictest_error + "; only our thread is reported");
    s.info["cyclictest"] = cyclictest_error;
    return s;
  }
  Series cs;
  cs.key = "cyclictest";
  cs.label = "cyclictest (rt-tests)";
  cs.note = "1 us histogram";
  for (const auto& [us, n] : ct_counts) {
    if (n != 0) cs.bins.push_back({static_cast<double>(us), static_cast<double>(us) + 1.0, n});
  }
  cs.overflow = ct_overflows;
  const double avg = ct_total > 0 ? ct_sum / static_cast<double>(ct_total) : 0.0;
  cs.summary = summarize_bins(cs.bins, ct_overflows, ct_min, ct_max, avg);
  s.info["cyclictest_overflows"] = ct_overflows;
  s.notes.push_back(
      "cyclictest writes 0 to /dev/cpu_dma_latency while it runs; our executor holds it too "
      "(RtPolicy::cpu_dma_latency_us, 0 by default), and so does picopilot-bench");
  if (ct_overflows != 0) {
    s.notes.push_back("cyclictest: " + std::to_string(ct_overflows) + " values above " +
                      std::to_string(c.histogram_max_us) + " us count as its max");
  }
  s.series.push_back(std::move(cs));
  s.ratios.push_back(
      ratio("rt_executor_over_cyclictest", "RealtimeExecutor / cyclictest (p50, p99)", s.series[0], s.series[1]));
  return s;
}

}  // namespace pp::bench
