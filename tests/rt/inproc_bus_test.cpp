// What the in-process bus promises beyond the behavioural bus tests it shares with iceoryx
// (bus_test.cpp): history to a late subscriber, queue depth with missed(), origin filtering, its
// WaitSet's wake-up, latch, timeout and stop, and no heap in publish, take, update and drain.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "bus_fixture.hpp"
#include "msgs/all.hpp"

using namespace pp;
using rt::Nanos;

namespace {
constexpr msgs::Topic<msgs::Odometry> kState{"test/inproc_state"};
constexpr msgs::Topic<msgs::MissionEvent> kEvents{"test/inproc_events"};
constexpr msgs::Topic<msgs::LaserScan> kScan{"test/inproc_scan"};

void publish_x(rt::Publisher<msgs::Odometry>& pub, double x) {
  msgs::Odometry m;
  m.x = x;
  REQUIRE(pub.publish(m));
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}
}  // namespace

TEST_CASE("in-process bus: no RouDi and no shared memory; one per process", "[inproc]") {
  REQUIRE(test_bus().mode() == rt::BusMode::in_process);
  CHECK(test_bus().in_process() != nullptr);
  CHECK_FALSE(test_bus().used_chunks());
  auto second = rt::Bus::start(rt::BusMode::in_process, "picopilot_second");
  REQUIRE_FALSE(second.ok());
  CHECK(second.error() == "bus: a Bus already exists in this process (one per process)");
}

TEST_CASE("in-process bus: a late latest-value subscriber gets each publisher's last sample only", "[inproc]") {
  rt::Publisher<msgs::Odometry> a(test_bus(), kState);
  rt::Publisher<msgs::Odometry> b(test_bus(), kState);
  for (int i = 1; i <= 4; ++i) publish_x(a, i);
  publish_x(b, 40.0);
  rt::Subscriber<msgs::Odometry> late(test_bus(), kState, rt::QueueKind::latest, 4);
  rt::Subscriber<msgs::Odometry> queued(test_bus(), kState, rt::QueueKind::queued, 4);
  CHECK(late.subscribed());
  std::vector<std::pair<double, rt::Origin>> got;
  late.drain_from([&](const msgs::Odometry& m, rt::Origin from) { got.emplace_back(m.x, from); });
  const std::vector<std::pair<double, rt::Origin>> history = {{4.0, a.origin()}, {40.0, b.origin()}};
  CHECK(got == history);
  CHECK(late.latest()->x == 40.0);
  CHECK_FALSE(queued.has_data());  // a queued topic asks for no history
  publish_x(a, 5.0);
  REQUIRE(queued.update());
  CHECK(queued.latest()->x == 5.0);
}

TEST_CASE("in-process bus: a queue keeps its newest `depth` samples and counts the rest missed", "[inproc]") {
  rt::Publisher<msgs::MissionEvent> pub(test_bus(), kEvents);
  rt::Subscriber<msgs::MissionEvent> sub(test_bus(), kEvents, rt::QueueKind::queued, 3);
  auto publish_up_to = [&](int last) {
    for (int i = static_cast<int>(pub.sequence()) + 1; i <= last; ++i) {
      msgs::MissionEvent e;
      e.cabinet = i;
      REQUIRE(pub.publish(e));
    }
  };
  publish_up_to(1);
  REQUIRE(sub.update());  // a gap is counted from the first sample taken
  publish_up_to(8);       // 7 into a queue of 3
  std::vector<int> seen;
  CHECK(sub.drain([&](const msgs::MissionEvent& e) { seen.push_back(e.cabinet); }) == 3);
  CHECK(seen == std::vector<int>{6, 7, 8});
  CHECK(sub.missed() == 4);
  CHECK(sub.received() == 4);
  CHECK_FALSE(sub.has_data());
}

TEST_CASE("in-process bus: accept_only takes one publisher's samples and refuses the others", "[inproc]") {
  rt::Publisher<msgs::Odometry> trusted(test_bus(), kState);
  rt::Publisher<msgs::Odometry> stranger(test_bus(), kState);
  REQUIRE(trusted.origin() != stranger.origin());
  rt::Subscriber<msgs::Odometry> only(test_bus(), kState, rt::QueueKind::queued, 8);
  only.accept_only(stranger.origin());
  publish_x(trusted, 1.0);
  publish_x(stranger, 2.0);
  publish_x(trusted, 3.0);
  std::vector<double> taken;
  CHECK(only.drain([&](const msgs::Odometry& m) { taken.push_back(m.x); }) == 1);
  CHECK(taken == std::vector<double>{2.0});
  CHECK(only.refused() == 2);
  CHECK(only.latest()->x == 2.0);
}

TEST_CASE("in-process bus: latest() stays valid and unchanged while the next sample is taken", "[inproc]") {
  rt::Publisher<msgs::Odometry> pub(test_bus(), kState);
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kState, rt::QueueKind::queued, 8);
  for (int i = 1; i <= 3; ++i) publish_x(pub, i);
  std::vector<double> previous;
  sub.drain([&](const msgs::Odometry& m) {
    previous.push_back(sub.latest() != nullptr ? sub.latest()->x : 0.0);
    CHECK(&m != sub.latest());
  });
  CHECK(previous == std::vector<double>{0.0, 1.0, 2.0});
  CHECK(sub.latest()->x == 3.0);
}

TEST_CASE("in-process WaitSet: a sample wakes the waiter or it waits its timeout", "[inproc][waitset]") {
  rt::Publisher<msgs::Odometry> pub(test_bus(), kState);
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kState);
  rt::WaitSet ws;
  REQUIRE(ws.in_process() != nullptr);
  REQUIRE(sub.attach(ws));
  CHECK_FALSE(sub.attach(ws));  // one WaitSet per subscriber

  auto t0 = std::chrono::steady_clock::now();
  ws.timed_wait(60 * rt::kNanosPerMilli);
  CHECK(elapsed_ms(t0) >= 55.0);  // nothing came: the whole timeout

  std::thread publisher([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    publish_x(pub, 1.0);
  });
  t0 = std::chrono::steady_clock::now();
  ws.timed_wait(5000 * rt::kNanosPerMilli);
  const double woke = elapsed_ms(t0);
  publisher.join();
  CHECK(woke >= 25.0);
  CHECK(woke < 2000.0);
  REQUIRE(sub.update());

  // A sample before the wait latches: the wait returns at once, and only once.
  publish_x(pub, 2.0);
  t0 = std::chrono::steady_clock::now();
  ws.timed_wait(5000 * rt::kNanosPerMilli);
  CHECK(elapsed_ms(t0) < 1000.0);
  t0 = std::chrono::steady_clock::now();
  ws.timed_wait(40 * rt::kNanosPerMilli);
  CHECK(elapsed_ms(t0) >= 35.0);
}

TEST_CASE("in-process WaitSet: once marked for destruction every wait returns at once", "[inproc][waitset]") {
  test_bus();  // a WaitSet takes the backend of the process's bus
  rt::WaitSet ws;
  REQUIRE(ws.in_process() != nullptr);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    ws.mark_for_destruction();
  });
  auto t0 = std::chrono::steady_clock::now();
  ws.timed_wait(5000 * rt::kNanosPerMilli);
  stopper.join();
  CHECK(elapsed_ms(t0) < 2000.0);
  t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 3; ++i) ws.timed_wait(5000 * rt::kNanosPerMilli);
  CHECK(elapsed_ms(t0) < 1000.0);
}

TEST_CASE("in-process WaitSet: a subscriber outliving its WaitSet is detached and not dangling", "[inproc][waitset]") {
  rt::Publisher<msgs::Odometry> pub(test_bus(), kState);
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kState);
  {
    rt::WaitSet ws;
    REQUIRE(sub.attach(ws));
  }
  publish_x(pub, 1.0);  // would write to the destroyed WaitSet's eventfd
  REQUIRE(sub.update());
  rt::WaitSet again;
  CHECK(sub.attach(again));
}

TEST_CASE("in-process bus: publish and publish_in_place and update and drain never allocate", "[inproc]") {
  rt::Publisher<msgs::LaserScan> pub(test_bus(), kScan);
  rt::Subscriber<msgs::LaserScan> latest(test_bus(), kScan);
  rt::Subscriber<msgs::LaserScan> queued(test_bus(), kScan, rt::QueueKind::queued, 4);
  rt::WaitSet ws;
  REQUIRE(queued.attach(ws));
  msgs::LaserScan scan{};
  std::size_t drained = 0;
  test::g_allocations = 0;
  test::g_counting = true;
  for (int i = 0; i < 50; ++i) {
    scan.count = static_cast<uint32_t>(i);
    pub.publish(scan);
    pub.publish_in_place([i](msgs::LaserScan& s) { s.count = static_cast<uint32_t>(i + 1000); });
    latest.update();
    drained += queued.drain([](const msgs::LaserScan&) {});
    ws.timed_wait(0);
  }
  test::g_counting = false;
  CHECK(test::g_allocations == 0);
  CHECK(drained == 100);
  CHECK(latest.latest()->count == 1049);
}
