// One FunctionTask on a RealtimeExecutor, then cyclictest; both report microseconds.
#include "bench/loop_latency.hpp"

#include <atomic>
#include <chrono>
#include <thread>

#include "bench/cyclictest.hpp"
#include "rt/executor.hpp"
#include "rt/task.hpp"

namespace pp::bench {

namespace {
constexpr uint64_t kWarmup = 100;
}

Series series_from_histogram(std::string key, std::string label, const rt::Histogram& h) {
  Series s;
  s.key = std::move(key);
  s.label = std::move(label);
  s.note = "rt histogram, 3.1 %";
  for (std::size_t b = 0; b < rt::Histogram::kBuckets; ++b) {
    const uint64_t n = h.bucket_count(b);
    if (n == 0) continue;
    s.bins.push_back({rt::to_micros(rt::Histogram::bucket_lower(b)), rt::to_micros(rt::Histogram::bucket_upper(b) + 1), n});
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

Section run_loop(const LoopOptions& o, const Progress& progress) {
  Section s;
  s.name = "loop";
  s.title = "loop: wake-up latency of a periodic SCHED_FIFO thread, " + std::to_string(o.period_us) +
            " us period, priority " + std::to_string(o.priority);
  s.info = {{"period_us", o.period_us}, {"priority", o.priority}, {"cycles", o.cycles}, {"warmup", kWarmup}};

  std::vector<std::string> warnings;
  rt::RtPolicy policy;
  policy.realtime = o.realtime;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  rt::RealtimeExecutor executor(policy);
  rt::TaskSpec spec;
  spec.name = "bench_loop";
  spec.period = o.period_us * rt::kNanosPerMicro;
  spec.deadline = spec.period;
  spec.priority = o.priority;
  std::atomic<uint64_t> cycles{0};
  const uint64_t last = o.cycles + kWarmup - 1;  // the warm-up's last cycle is measured too
  rt::FunctionTask* self = nullptr;
  rt::FunctionTask task(spec, [&](rt::Nanos) {
    const uint64_t k = cycles.fetch_add(1, std::memory_order_relaxed) + 1;
    if (k == kWarmup) self->stats().wakeup.reset();
    if (k >= last) executor.request_stop();
  });
  self = &task;
  executor.add(task);
  if (progress) progress("loop: RealtimeExecutor task, " + std::to_string(o.cycles) + " cycles");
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
      progress("loop: " + std::to_string(cycles.load()) + "/" + std::to_string(last) + " cycles");
    }
  }
  runner.join();
  const rt::TaskStats& st = task.stats();
  const rt::SchedMode mode = st.sched.load();
  s.series.push_back(series_from_histogram("rt_executor", "RealtimeExecutor 1 kHz task (rt/)", st.wakeup));
  s.info["rt_executor_sched"] = rt::to_string(mode);
  s.info["rt_executor_degraded"] = executor.degraded();
  s.info["rt_executor_skipped_cycles"] = st.skipped_cycles.load();
  s.info["rt_executor_deadline_misses"] = st.deadline_misses.load();
  for (const std::string& w : warnings) s.notes.push_back("executor: " + w);
  if (mode == rt::SchedMode::degraded) s.notes.push_back("our thread fell back to SCHED_OTHER (SCHED_FIFO refused)");
  if (mode == rt::SchedMode::other) s.notes.push_back("our thread ran on SCHED_OTHER (real time not asked)");

  if (!o.cyclictest) {
    s.notes.push_back("cyclictest not run (--no-cyclictest)");
    return s;
  }
  CyclictestOptions c;
  c.path = o.cyclictest_path;
  c.priority = o.priority;
  c.interval_us = o.period_us;
  c.loops = o.cycles;
  s.info["cyclictest_command"] = cyclictest_command(c);
  if (progress) progress("loop: " + cyclictest_command(c) + " (about " + std::to_string(o.cycles * o.period_us / 1000000) + " s)");
  auto ct = run_cyclictest(c);
  if (!ct) {
    s.notes.push_back("cyclictest: " + ct.error() + "; only our thread is reported");
    s.info["cyclictest"] = ct.error();
    return s;
  }
  Series cs;
  cs.key = "cyclictest";
  cs.label = "cyclictest (rt-tests)";
  cs.note = "1 us histogram";
  cs.bins = ct->bins;
  cs.overflow = ct->overflows;
  cs.summary = summarize_bins(ct->bins, ct->overflows, ct->min_us, ct->max_us, ct->avg_us);
  s.info["cyclictest_overflows"] = ct->overflows;
  s.notes.push_back("cyclictest also writes 0 to /dev/cpu_dma_latency while it runs; our executor does not");
  if (ct->overflows != 0) {
    s.notes.push_back("cyclictest: " + std::to_string(ct->overflows) + " values above " +
                      std::to_string(c.histogram_max_us) + " us count as its max");
  }
  s.series.push_back(std::move(cs));
  s.ratios.push_back(ratio("rt_executor_over_cyclictest", "RealtimeExecutor / cyclictest (p50, p99)",
                           s.series[0], s.series[1]));
  return s;
}

}  // namespace pp::bench
