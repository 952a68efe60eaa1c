// Executors with bus triggers: lockstep ordering and determinism, a WaitSet-woken real-time
// thread, and the health publisher.
#include <catch2/catch.hpp>
#include <chrono>
#include <sstream>
#include <thread>

#include "bus_fixture.hpp"
#include "rt/executor.hpp"
#include "rt/health.hpp"

using namespace pp;
using rt::Nanos;

namespace {
constexpr Nanos ms(int v) { return v * rt::kNanosPerMilli; }
constexpr msgs::Topic<msgs::Odometry> kTicks{"test/ticks"};
constexpr msgs::Topic<msgs::BaseCommand> kReplies{"test/replies"};

// A producer (10 ms, priority 10) publishes ticks; a consumer (triggered on ticks, period 25 ms,
// priority 20) answers each on another topic; a recorder (triggered on replies, priority 5) logs.
struct Pipeline {
  std::vector<std::string> trace;
  rt::Publisher<msgs::Odometry> tick_pub{test_bus(), kTicks};
  rt::Subscriber<msgs::Odometry> tick_sub{test_bus(), kTicks};
  rt::Publisher<msgs::BaseCommand> reply_pub{test_bus(), kReplies};
  rt::Subscriber<msgs::BaseCommand> reply_sub{test_bus(), kReplies, rt::QueueKind::queued, 16};
  int ticks = 0;
  rt::FunctionTask producer{{"producer", ms(10), ms(10), 10}, [this](Nanos now) {
                              msgs::Odometry m;
                              m.header.stamp_ns = now;
                              m.x = ++ticks;
                              tick_pub.publish(m);
                              trace.push_back(std::to_string(now / ms(1)) + " producer " + std::to_string(ticks));
                            }};
  rt::FunctionTask consumer{{"consumer", ms(25), ms(25), 20}, [this](Nanos now) {
                              const bool fresh = tick_sub.update();
                              std::string what =
                                  fresh ? "tick " + std::to_string(static_cast<int>(tick_sub.latest()->x)) : "timeout";
                              if (fresh) {
                                msgs::BaseCommand c;
                                c.header.stamp_ns = now;
                                c.vx = tick_sub.latest()->x;
                                reply_pub.publish(c);
                              }
                              trace.push_back(std::to_string(now / ms(1)) + " consumer " + what);
                            }};
  rt::FunctionTask recorder{{"recorder", ms(1000), ms(1000), 5}, [this](Nanos now) {
                              reply_sub.drain([&](const msgs::BaseCommand& c) {
                                trace.push_back(std::to_string(now / ms(1)) + " recorder " +
                                                std::to_string(static_cast<int>(c.vx)) + " seq " +
                                                std::to_string(c.header.seq));
                              });
                            }};
  Pipeline() {
    REQUIRE(rt::wait_subscribed({&tick_sub, &reply_sub}, 5000));
    consumer.wake_on(tick_sub);
    recorder.wake_on(reply_sub);
  }
};

std::vector<std::string> run_pipeline(Nanos t_end) {
  rt::SimClock clock(0);
  Pipeline p;
  rt::LockstepExecutor ex(clock);
  ex.add(p.producer);
  ex.add(p.consumer);
  ex.add(p.recorder);
  ex.run_until(t_end);
  CHECK(ex.livelocks() == 0);
  return p.trace;
}
}  // namespace

TEST_CASE("lockstep: a sample wakes its reader at the same instant, by priority", "[lockstep][bus]") {
  const std::vector<std::string> expected = {
      "0 consumer timeout",  // due at 0, highest priority, nothing yet
      "0 producer 1",        // publishes: the consumer (20) outranks the recorder's release (5)
      "0 consumer tick 1",   "0 recorder 1 seq 1", "10 producer 2",       "10 consumer tick 2",
      "10 recorder 2 seq 2", "20 producer 3",      "20 consumer tick 3",  "20 recorder 3 seq 3",
      "25 consumer timeout",  // its period: runs even without a sample
      "30 producer 4",       "30 consumer tick 4", "30 recorder 4 seq 4",
  };
  CHECK(run_pipeline(ms(30)) == expected);
}

TEST_CASE("lockstep: the same run twice gives the same message sequence", "[lockstep][bus]") {
  const auto first = run_pipeline(ms(2000));
  const auto second = run_pipeline(ms(2000));
  CHECK(first.size() > 600);
  CHECK(first == second);
}

TEST_CASE("realtime executor: a triggered thread is woken by its WaitSet", "[realtime_executor][bus]") {
  rt::RtPolicy policy;
  policy.realtime = false;
  rt::RealtimeExecutor ex(policy);
  rt::Publisher<msgs::Odometry> pub(test_bus(), kTicks);
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kTicks, rt::QueueKind::queued, 256);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  std::atomic<int> published{0};
  std::vector<uint64_t> seqs;  // written by the consumer thread only, read after join
  rt::FunctionTask producer({"producer", ms(2), ms(2), 10}, [&](Nanos now) {
    if (published.load() >= 100) return;
    msgs::Odometry m;
    m.header.stamp_ns = now;
    if (pub.publish(m)) ++published;
  });
  rt::FunctionTask consumer({"consumer", ms(10'000), ms(10'000), 20},
                            [&](Nanos) { sub.drain([&](const msgs::Odometry& m) { seqs.push_back(m.header.seq); }); });
  consumer.wake_on(sub);
  ex.add(producer);
  ex.add(consumer);
  std::thread runner([&] { ex.run(); });
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (consumer.stats().cycles.load() < 20 || published.load() < 100) {
    REQUIRE(std::chrono::steady_clock::now() < until);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ex.request_stop();
  runner.join();
  sub.drain([&](const msgs::Odometry& m) { seqs.push_back(m.header.seq); });

  // With a 10 s period, every cycle after the first release was woken by a sample.
  CHECK(consumer.stats().timer_cycles.load() == 1);
  CHECK(consumer.stats().event_cycles.load() >= 19);
  REQUIRE(seqs.size() == 100);
  for (std::size_t i = 0; i < seqs.size(); ++i) CHECK(seqs[i] == i + 1);
  CHECK(sub.missed() == 0);
}

// A trigger whose attachment takes 150 ms, as a WaitSet's request to RouDi can under load.
struct SlowToAttach final : rt::SubscriberBase {
  SlowToAttach() noexcept : SubscriberBase("test/slow") {}
  bool has_data() const noexcept override { return false; }
  bool subscribed() const noexcept override { return true; }
  bool attach(rt::WaitSet&) noexcept override {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    return true;
  }
};

TEST_CASE("realtime executor: the first release comes after every thread has set itself up",
          "[realtime_executor][bus]") {
  test_bus();  // a WaitSet needs the runtime
  rt::RtPolicy policy;
  policy.realtime = false;
  rt::RealtimeExecutor ex(policy);
  SlowToAttach slow_trigger;
  // Before the gate, the first release was 10 ms after run(): the slow task started 140 ms late
  // (a deadline miss and skipped releases), and its periodic sibling ran before it was ready.
  rt::FunctionTask slow({"slow", ms(50), ms(40), 20}, [](Nanos) {});
  slow.wake_on(slow_trigger);
  std::atomic<Nanos> sibling_first{0};
  rt::FunctionTask sibling({"sibling", ms(50), ms(40), 10}, [&](Nanos now) {
    Nanos none = 0;
    sibling_first.compare_exchange_strong(none, now);
  });
  ex.add(slow);
  ex.add(sibling);
  const Nanos started = rt::monotonic_clock().now();
  std::thread runner([&] { ex.run(); });
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (slow.stats().timer_cycles.load() < 3) {
    REQUIRE(std::chrono::steady_clock::now() < until);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ex.request_stop();
  runner.join();
  CHECK(sibling_first.load() - started >= ms(150));
  CHECK(slow.stats().deadline_misses.load() == 0);
  CHECK(slow.stats().skipped_cycles.load() == 0);
}

TEST_CASE("health: the publisher sends every task's ThreadHealth each period", "[health][bus]") {
  rt::SimClock clock(0);
  rt::LockstepExecutor ex(clock);
  rt::FunctionTask fast({"fast", ms(100), ms(50), 50}, [](Nanos) {});
  rt::FunctionTask slow({"slow", ms(500), ms(100), 40}, [](Nanos) {});
  rt::HealthPublisher health(test_bus(), {"health", ms(1000), ms(100), 1}, {&fast, &slow});
  rt::Subscriber<msgs::ThreadHealth> sub(test_bus(), topics::kHealth, rt::QueueKind::queued, 32);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  ex.add(fast);
  ex.add(slow);
  ex.add(health);
  ex.run_until(ms(2000));

  std::vector<std::string> got;
  sub.drain([&](const msgs::ThreadHealth& h) {
    got.push_back(std::to_string(h.header.stamp_ns / ms(1)) + " " + h.name + " " + std::to_string(h.cycles) + " " +
                  std::to_string(h.deadline_misses) + " " + (h.realtime ? "rt" : "not-rt"));
  });
  const std::vector<std::string> expected = {
      "0 fast 1 0 not-rt",     "0 slow 1 0 not-rt",    "0 health 0 0 not-rt",
      "1000 fast 11 0 not-rt", "1000 slow 3 0 not-rt", "1000 health 1 0 not-rt",
      "2000 fast 21 0 not-rt", "2000 slow 5 0 not-rt", "2000 health 2 0 not-rt",
  };
  CHECK(got == expected);
  CHECK(sub.missed() == 0);

  std::ostringstream table;
  rt::print_health_table(table, {&fast, &slow, &health}, false);
  const std::string t = table.str();
  CHECK_THAT(t, Catch::Contains("lockstep"));
  CHECK_THAT(t, Catch::Contains("fast") && Catch::Contains("slow") && Catch::Contains("health"));
  CHECK(std::count(t.begin(), t.end(), '\n') == 5);  // title, header, 3 tasks
  CHECK_THAT(rt::health_line({&fast}, ms(2000), false), Catch::StartsWith("t=2.0s | fast 21 cyc 0 miss 0 skip"));
}
