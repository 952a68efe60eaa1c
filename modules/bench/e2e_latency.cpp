// The observer records (stamp, arrival) per topic during the run; the matching of scans to the
// commands that answer them is done afterwards, from those records.
#include "bench/e2e_latency.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

#include "bench/loop_latency.hpp"
#include "bench/module_cycles.hpp"
#include "bench/realtime.hpp"
#include "bench/ros_reflex.hpp"
#include "bench/synthetic_scans.hpp"
#include "msgs/topics.hpp"
#include "nodes/safety_node.hpp"
#include "rt/executor.hpp"

namespace pp::bench {

namespace {

struct Event {
  rt::Nanos stamp;    // the message's header stamp
  rt::Nanos arrival;  // CLOCK_MONOTONIC when the observer took it
};

// A queued subscription whose arrivals go into a preallocated log (no allocation while running).
template <typename T>
struct Watched {
  Watched(rt::Bus& bus, msgs::Topic<T> topic, std::size_t capacity) : sub(bus, topic, rt::QueueKind::queued, 256) {
    log.reserve(capacity);
  }
  void drain() {
    sub.drain([&](const T& m) {
      if (log.size() < log.capacity()) log.push_back({m.header.stamp_ns, rt::monotonic_now()});
    });
  }
  rt::Subscriber<T> sub;
  std::vector<Event> log;
};

// Runs the observer loop on its own thread until stop: every watched topic drained on each wake,
// upstream topics first, so a command never looks older than the request it answers.
class Observer {
 public:
  Observer() = default;
  Observer(const Observer&) = delete;
  Observer& operator=(const Observer&) = delete;
  ~Observer() { stop(); }
  template <typename... W>
  void start(int priority, bool realtime, W&... watched) {
    thread_ = std::thread([this, priority, realtime, &watched...] {
      fifo_ = realtime && make_thread_realtime(priority);
      rt::WaitSet ws;
      (watched.sub.attach(ws), ...);
      ready_ = true;
      while (!stop_.load()) {
        ws.timed_wait(50 * rt::kNanosPerMilli);
        (watched.drain(), ...);
      }
      (watched.drain(), ...);
    });
    while (!ready_.load()) std::this_thread::yield();
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool fifo() const { return fifo_; }

 private:
  std::thread thread_;
  std::atomic<bool> stop_{false}, ready_{false};
  bool fifo_ = false;
};

// The first event at or after index `from` with stamp >= t (logs are in arrival order).
const Event* first_stamped_after(const std::vector<Event>& log, rt::Nanos t, std::size_t& from) {
  for (; from < log.size(); ++from) {
    if (log[from].stamp >= t) return &log[from];
  }
  return nullptr;
}

// Long on purpose, as every benchmark runner here: set up, measure, tear down and report in the
// order they run, so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
void run_reflex(rt::Bus& bus, const system::Parameters& parameters, const E2eOptions& o, const Progress& progress,
                Section& s) {
  safety::SafetyParams params = parameters.safety;
  params.watched_threads.clear();  // no heartbeats here: only the scan path is measured
  rt::TaskSpec spec = parameters.tasks.safety;
  spec.period = rt::kNanosPerSecond;  // practically event-driven: each command answers one input
  std::vector<std::string> warnings;
  rt::RtPolicy policy;
  policy.realtime = o.realtime;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };

  auto node = std::make_unique<nodes::SafetyNode>(bus, spec, params);
  rt::Publisher<msgs::LaserScan> scan_pub(bus, topics::kBaseScan);
  rt::Publisher<msgs::Odometry> odom_pub(bus, topics::kBaseOdom);
  rt::Publisher<msgs::BaseCommand> request_pub(bus, topics::kCommandRequest);
  rt::Publisher<msgs::Obstacles> obstacles_pub(bus, topics::kObstacles);
  Watched<msgs::BaseCommand> commands(bus, topics::kBaseCommand, 4 * o.samples + 100);
  if (!rt::wait_subscribed({&commands.sub}, 5000)) {
    s.notes.push_back("reflex: could not subscribe to base/cmd");
    return;
  }
  const std::vector<msgs::LaserScan> scans = cast_scans(room(-2.0, -1.5, 3.0, 1.5), 64);
  rt::RealtimeExecutor executor(policy);
  executor.add(*node);
  std::thread runner([&] { executor.run(); });
  Observer observer;
  observer.start(o.observer_priority, o.realtime, commands);

  std::vector<rt::Nanos> scan_stamps;
  scan_stamps.reserve(o.samples);
  std::atomic<std::size_t> published{0};
  bool driver_fifo = false;
  const std::size_t warmup = 20;
  std::thread driver([&] {
    driver_fifo = o.realtime && make_thread_realtime(85);  // as the simulated base's sensors
    const rt::Nanos period = 10 * rt::kNanosPerMilli;
    rt::Nanos next = rt::monotonic_now() + 50 * rt::kNanosPerMilli;
    for (std::size_t i = 0; i < o.samples + warmup; ++i) {
      rt::monotonic_clock().sleep_until(next);
      // Inputs the monitor needs fresh, 3 ms before the scan: their own cycle is done by then.
      msgs::Odometry odom;
      odom.header.stamp_ns = rt::monotonic_now();
      odom_pub.publish(odom);
      msgs::Obstacles obstacles;
      obstacles.header.stamp_ns = odom.header.stamp_ns;
      obstacles_pub.publish(obstacles);
      msgs::BaseCommand request;
      request.header.stamp_ns = odom.header.stamp_ns;
      request.vx = 0.3;
      request.source = msgs::CommandSource::control;
      request_pub.publish(request);
      rt::monotonic_clock().sleep_until(next + 3 * rt::kNanosPerMilli);
      rt::Nanos stamp = 0;
      scan_pub.publish_in_place([&](msgs::LaserScan& out) {
        const msgs::LaserScan& src = scans[i % scans.size()];
        std::memcpy(&out, &src, sizeof out);
        stamp = rt::monotonic_now();
        out.header.stamp_ns = stamp;
      });
      if (i >= warmup) scan_stamps.push_back(stamp);
      published.store(i + 1);
      next += period;
    }
  });
  auto shown = std::chrono::steady_clock::now();
  while (published.load() < o.samples + warmup) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (progress && std::chrono::steady_clock::now() - shown >= std::chrono::seconds(2)) {
      shown = std::chrono::steady_clock::now();
      progress("e2e reflex: " + std::to_string(published.load()) + "/" + std::to_string(o.samples + warmup) + " scans");
    }
  }
  driver.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the last answer
  executor.request_stop();
  runner.join();
  observer.stop();
  const msgs::SafetyStatus last = node->last_status();
  node.reset();

  std::vector<double> total, wake;
  std::size_t from = 0, unanswered = 0;
  for (rt::Nanos st : scan_stamps) {
    const Event* e = first_stamped_after(commands.log, st, from);
    // The next request comes 7 ms after the scan: a command stamped after that answers it instead.
    if (e == nullptr || e->stamp - st >= 7 * rt::kNanosPerMilli) {
      ++unanswered;
      continue;
    }
    total.push_back(rt::to_micros(e->arrival - st));
    wake.push_back(rt::to_micros(e->stamp - st));
  }
  s.series.push_back(
      make_series("reflex_bus", "reflex: scan published -> gated base/cmd (SafetyNode)", std::move(total)));
  s.series.push_back(make_series("reflex_wake", "reflex: scan published -> safety cycle starts", std::move(wake)));
  const bool all_fifo = observer.fifo() && driver_fifo && !executor.degraded();
  s.info["reflex"] = {{"scans", scan_stamps.size()},
                      {"unanswered", unanswered},
                      {"rate_hz", 100},
                      {"scheduling", sched_text(o.realtime, all_fifo, spec.priority)},
                      {"safety_priority", spec.priority},
                      {"observer_priority", o.observer_priority},
                      {"last_state", static_cast<int>(last.state)},
                      {"last_reason", static_cast<int>(last.reason)}};
  for (const std::string& w : warnings) s.notes.push_back("reflex executor: " + w);
  if (o.realtime && !all_fifo)
    s.notes.push_back("reflex: SCHED_FIFO refused for some threads: fell back to SCHED_OTHER");
  if (unanswered != 0)
    s.notes.push_back("reflex: " + std::to_string(unanswered) + " scans had no command before the next request (7 ms)");
}

// Long on purpose, as every benchmark runner here: set up, measure, tear down and report in the
// order they run, so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
void run_pipeline(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                  const system::Parameters& parameters, const E2eOptions& o, const Progress& progress, Section& s) {
  const double seconds = std::max(1.0, static_cast<double>(o.samples) / 30.0);
  const std::size_t cap = static_cast<std::size_t>(seconds * 400) + 1000;
  Watched<msgs::LaserScan> raw(bus, topics::kBaseScan, cap);
  Watched<msgs::LaserScan> sensed(bus, topics::kSensingScan, cap);
  Watched<msgs::PoseEstimate> pose(bus, topics::kPose, cap);
  Watched<msgs::Obstacles> obstacles(bus, topics::kObstacles, cap);
  Watched<msgs::BaseCommand> request(bus, topics::kCommandRequest, cap);
  Watched<msgs::BaseCommand> command(bus, topics::kBaseCommand, cap);
  Observer observer;
  observer.start(o.observer_priority, o.realtime, raw, sensed, pose, obstacles, request, command);

  system::RunOptions run;
  run.clocking = system::Clocking::realtime;
  run.quiet = true;
  // Each stage's work beside its latency: the execution time of its cycles that found input.
  std::vector<std::pair<std::string, rt::Histogram>> work;
  run.on_stopped = [&](const std::vector<const rt::Task*>& tasks) {
    for (const char* name : {"sensing", "localization", "obstacles", "control", "safety"}) {
      for (const rt::Task* t : tasks) {
        if (t->spec().name == name) work.emplace_back(name, t->stats().input_exec);
      }
    }
  };
  double shown = 0.0;
  run.on_watch = [&](double t) {
    if (t >= seconds) system::interrupt();
    if (progress && t - shown >= 2.0) {
      shown = t;
      char line[96];
      std::snprintf(line, sizeof line, "e2e pipeline: %.0f/%.0f s real time, %zu scans", t, seconds, raw.log.size());
      progress(line);
    }
  };
  auto report = system::run_scenario(bus, scenario, map, parameters, run);
  observer.stop();
  if (!report) {
    s.notes.push_back("pipeline: " + report.error());
    return;
  }

  std::vector<double> to_raw, to_sensed, to_pose, to_obstacles, to_request, to_command;
  std::size_t incomplete = 0;
  auto find = [](const std::vector<Event>& log, rt::Nanos stamp, rt::Nanos not_before) -> const Event* {
    for (const Event& e : log) {
      if (e.stamp == stamp && e.arrival >= not_before) return &e;
    }
    return nullptr;
  };
  std::size_t req_from = 0, cmd_from = 0;
  for (const Event& scan : raw.log) {
    const rt::Nanos st = scan.stamp;
    const Event* se = find(sensed.log, st, 0);
    const Event* pe = se ? find(pose.log, st, se->arrival) : nullptr;
    const Event* oe = se ? find(obstacles.log, st, se->arrival) : nullptr;
    if (se == nullptr || pe == nullptr || oe == nullptr) {
      ++incomplete;
      continue;
    }
    const rt::Nanos ready = std::max(se->arrival, oe->arrival);
    // The first control request that left after the scan's obstacle list was there, from a cycle
    // that began after the scan was validated. Control is woken by the obstacle list and reads the
    // newest pose without waiting for this scan's (localization runs beside the tracker), so the
    // pose is a branch of its own here. The cycle may begin before the observer (on the other CPU)
    // has stamped the list's arrival: the cycle's start is not compared with `ready`, its
    // request's arrival is.
    std::size_t r = req_from;
    const Event* re = nullptr;
    for (; r < request.log.size(); ++r) {
      if (request.log[r].stamp >= se->arrival && request.log[r].arrival >= ready) {
        re = &request.log[r];
        break;
      }
    }
    if (re == nullptr) {
      ++incomplete;
      continue;
    }
    req_from = r;
    // The first safety cycle after that request: stamped after the control cycle began, arrived after it.
    std::size_t c = cmd_from;
    const Event* ce = nullptr;
    for (; c < command.log.size(); ++c) {
      if (command.log[c].stamp >= re->stamp && command.log[c].arrival >= re->arrival) {
        ce = &command.log[c];
        break;
      }
    }
    if (ce == nullptr) {
      ++incomplete;
      continue;
    }
    const rt::Nanos pub = scan.arrival;  // the scan as the observer saw it published
    to_raw.push_back(rt::to_micros(scan.arrival - st));
    to_sensed.push_back(rt::to_micros(se->arrival - pub));
    to_pose.push_back(rt::to_micros(pe->arrival - pub));
    to_obstacles.push_back(rt::to_micros(oe->arrival - pub));
    to_request.push_back(rt::to_micros(re->arrival - pub) / 1000.0);
    to_command.push_back(rt::to_micros(ce->arrival - pub) / 1000.0);
  }
  char period[96];
  std::snprintf(period, sizeof period, " (control woken by the obstacle list, fallback %g ms)",
                rt::to_micros(parameters.tasks.control.period) / 1000.0);
  s.series.push_back(
      make_series("pipeline_base_scan", "pipeline: scan stamped -> published (sim ray casting)", std::move(to_raw)));
  s.series.push_back(make_series("pipeline_sensing", "pipeline: scan published -> sensing/scan", std::move(to_sensed)));
  s.series.push_back(make_series("pipeline_pose", "pipeline: scan published -> localization/pose", std::move(to_pose)));
  s.series.push_back(
      make_series("pipeline_obstacles", "pipeline: scan published -> world/obstacles", std::move(to_obstacles)));
  s.series.push_back(make_series("pipeline_request", std::string("pipeline: scan published -> control/cmd") + period,
                                 std::move(to_request), "ms"));
  s.series.push_back(make_series("pipeline_command", "pipeline: scan published -> gated base/cmd (full pipeline)",
                                 std::move(to_command), "ms"));
  // The work of each stage (its cycles' execution time when input was waiting), beside the latencies: their
  // sum is what the chain costs without the wake-ups and the waiting.
  double work_p50_sum = 0.0;
  for (const auto& [name, h] : work) {
    Series w = series_from_histogram("pipeline_work_" + name, "pipeline work: " + name + ", a cycle with input", h);
    work_p50_sum += w.summary.p50;
    s.series.push_back(std::move(w));
  }
  s.info["pipeline_work_p50_sum_us"] = work_p50_sum;
  s.info["pipeline"] = {{"scenario", scenario.source},
                        {"seconds", seconds},
                        {"scans", raw.log.size()},
                        {"incomplete", incomplete},
                        {"observer_fifo", observer.fifo()},
                        {"control_period_ms", rt::to_micros(parameters.tasks.control.period) / 1000.0}};
  if (incomplete != 0) {
    s.notes.push_back("pipeline: " + std::to_string(incomplete) + " of " + std::to_string(raw.log.size()) +
                      " scans not followed through (flagged by sensing, no pose or obstacles yet, or the run ended)");
  }
  if (o.realtime && !observer.fifo()) s.notes.push_back("pipeline: the observer fell back to SCHED_OTHER");
}

}  // namespace

Section run_e2e(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                const system::Parameters& parameters, const E2eOptions& o, const Progress& progress) {
  Section s;
  s.name = "e2e";
  s.title = "e2e: from a scan's publication to the gated BaseCommand";
  if (o.reflex) {
    if (progress) progress("e2e: reflex (SafetyNode on the bus), " + std::to_string(o.samples) + " scans at 100 Hz");
    run_reflex(bus, parameters, o, progress, s);
    if (progress) progress("e2e: safety monitor in process");
    ModuleOptions m;
    m.samples = std::max<std::size_t>(o.samples, 100);
    const ScopedRealtime rt(o.realtime, 70);
    Section cycle = run_safety_cycle(m);
    s.info["in_process_scheduling"] = sched_text(o.realtime, rt.granted(), 70);
    for (Series& series : cycle.series) {
      if (series.key == "open_room_reaction" || series.key == "corridor_reaction") {
        series.key = "in_process_" + series.key;
        series.label = "in process: " + series.label.substr(std::strlen("safety "));
        s.series.push_back(std::move(series));
      }
    }
  }
  if (o.ros) {
    if (progress) progress("e2e: reflex over ROS against ros-sim (" + o.ros_scenario + ")");
    run_ros_reflex(bus, parameters, o, progress, s);
  }
  if (o.pipeline) {
    if (progress) progress("e2e: full pipeline in real time on " + scenario.source);
    run_pipeline(bus, scenario, map, parameters, o, progress, s);
  }
  return s;
}

}  // namespace pp::bench
