// The bus: round trip of every topic's message type, latest vs queued, sequence gaps, stale data,
// zero-copy publishing, and the second-RouDi error. Built twice: on the embedded iceoryx bus
// (rt_bus_test) and on the in-process bus (rt_inproc_bus_test, PICOPILOT_TEST_IN_PROCESS).
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "bus_fixture.hpp"
#include "msgs/all.hpp"

using namespace pp;
using rt::Nanos;

namespace {
template <typename T>
void round_trip(msgs::Topic<T> topic, const std::function<void(T&)>& fill, const std::function<void(const T&)>& check) {
  INFO("topic " << topic.name);
  rt::Publisher<T> pub(test_bus(), topic);
  rt::Subscriber<T> sub(test_bus(), topic);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  T msg{};
  fill(msg);
  msg.header.stamp_ns = 123456789;
  REQUIRE(pub.publish(msg));
  CHECK(msg.header.seq == 1);
  REQUIRE(sub.update());
  REQUIRE(sub.latest() != nullptr);
  CHECK(sub.latest()->header.seq == 1);
  CHECK(sub.latest()->header.stamp_ns == 123456789);
  check(*sub.latest());
  CHECK_FALSE(sub.update());
  CHECK(sub.received() == 1);
  CHECK(sub.missed() == 0);
}

void fill_scan(msgs::LaserScan& m) {
  m.angle_min = -2.0;
  m.angle_increment = 4.0 / 999.0;
  m.range_min = 0.01f;
  m.range_max = 10.0f;
  m.count = 1000;
  for (uint32_t i = 0; i < m.count; ++i) m.ranges[i] = 0.5f + 0.001f * static_cast<float>(i);
}
void check_scan(const msgs::LaserScan& m) {
  CHECK(m.angle_min == -2.0);
  CHECK(m.angle_increment == 4.0 / 999.0);
  CHECK(m.range_min == 0.01f);
  CHECK(m.range_max == 10.0f);
  REQUIRE(m.count == 1000);
  for (uint32_t i = 0; i < m.count; ++i) REQUIRE(m.ranges[i] == 0.5f + 0.001f * static_cast<float>(i));
  CHECK(m.ranges[1000] == 0.0f);
}
void fill_odom(msgs::Odometry& m) {
  m.x = 1.5;
  m.y = -2.25;
  m.theta = 0.75;
  m.vx = 0.3;
  m.vy = -0.1;
  m.w = 0.9;
}
void check_odom(const msgs::Odometry& m) {
  CHECK(m.x == 1.5);
  CHECK(m.y == -2.25);
  CHECK(m.theta == 0.75);
  CHECK(m.vx == 0.3);
  CHECK(m.vy == -0.1);
  CHECK(m.w == 0.9);
}
void fill_cmd(msgs::BaseCommand& m) {
  m.vx = 0.4;
  m.vy = -0.2;
  m.w = 1.1;
  m.source = msgs::CommandSource::control;
}
void check_cmd(const msgs::BaseCommand& m) {
  CHECK(m.vx == 0.4);
  CHECK(m.vy == -0.2);
  CHECK(m.w == 1.1);
  CHECK(m.source == msgs::CommandSource::control);
}
}  // namespace

TEST_CASE("bus: every topic's message type makes the round trip", "[bus]") {
  round_trip<msgs::LaserScan>(topics::kBaseScan, fill_scan, check_scan);
  round_trip<msgs::LaserScan>(topics::kSensingScan, fill_scan, check_scan);
  round_trip<msgs::Odometry>(topics::kBaseOdom, fill_odom, check_odom);
  round_trip<msgs::Odometry>(topics::kSensingOdom, fill_odom, check_odom);
  round_trip<msgs::BaseCommand>(topics::kBaseCommand, fill_cmd, check_cmd);
  round_trip<msgs::BaseCommand>(topics::kCommandRequest, fill_cmd, check_cmd);
  round_trip<msgs::GroundTruth>(
      topics::kGroundTruth,
      [](msgs::GroundTruth& m) {
        m.x = 3.0;
        m.y = 4.0;
        m.theta = -1.0;
        m.vx = 0.2;
        m.vy = 0.1;
        m.w = -0.5;
      },
      [](const msgs::GroundTruth& m) {
        CHECK(m.x == 3.0);
        CHECK(m.y == 4.0);
        CHECK(m.theta == -1.0);
        CHECK(m.vx == 0.2);
        CHECK(m.vy == 0.1);
        CHECK(m.w == -0.5);
      });
  round_trip<msgs::PoseEstimate>(
      topics::kPose,
      [](msgs::PoseEstimate& m) {
        m.x = 1.0;
        m.y = 2.0;
        m.theta = 3.0;
        for (int i = 0; i < 9; ++i) m.covariance[i] = 0.1 * i;
        m.converged = true;
      },
      [](const msgs::PoseEstimate& m) {
        CHECK(m.x == 1.0);
        CHECK(m.y == 2.0);
        CHECK(m.theta == 3.0);
        for (int i = 0; i < 9; ++i) CHECK(m.covariance[i] == 0.1 * i);
        CHECK(m.converged);
      });
  round_trip<msgs::Obstacles>(
      topics::kObstacles,
      [](msgs::Obstacles& m) {
        m.count = msgs::Obstacles::kMaxObstacles;
        for (uint32_t i = 0; i < m.count; ++i) {
          m.items[i].id = i + 100;
          m.items[i].x = i * 0.5;
          m.items[i].y = -1.0 * i;
          m.items[i].length = 0.3;
          m.items[i].width = 0.2;
          m.items[i].vx = 0.01 * i;
          m.items[i].vy = -0.02 * i;
          m.items[i].distance = 1.0 + i;
          m.items[i].dynamic = i % 2 == 1;
        }
      },
      [](const msgs::Obstacles& m) {
        REQUIRE(m.count == msgs::Obstacles::kMaxObstacles);
        for (uint32_t i = 0; i < m.count; ++i) {
          CHECK(m.items[i].id == i + 100);
          CHECK(m.items[i].x == i * 0.5);
          CHECK(m.items[i].y == -1.0 * i);
          CHECK(m.items[i].length == 0.3);
          CHECK(m.items[i].width == 0.2);
          CHECK(m.items[i].vx == 0.01 * i);
          CHECK(m.items[i].vy == -0.02 * i);
          CHECK(m.items[i].distance == 1.0 + i);
          CHECK(m.items[i].dynamic == (i % 2 == 1));
        }
      });
  round_trip<msgs::NavGoal>(
      topics::kGoal,
      [](msgs::NavGoal& m) {
        m.id = 42;
        m.active = true;
        m.x = 5.0;
        m.y = 6.0;
        m.theta = 1.5;
        m.tolerance_xy = 0.1;
        m.tolerance_theta = 0.2;
      },
      [](const msgs::NavGoal& m) {
        CHECK(m.id == 42);
        CHECK(m.active);
        CHECK(m.x == 5.0);
        CHECK(m.y == 6.0);
        CHECK(m.theta == 1.5);
        CHECK(m.tolerance_xy == 0.1);
        CHECK(m.tolerance_theta == 0.2);
      });
  round_trip<msgs::Path>(
      topics::kPath,
      [](msgs::Path& m) {
        m.goal_id = 42;
        m.status = msgs::PathStatus::valid;
        m.count = msgs::Path::kMaxPoses;
        for (uint32_t i = 0; i < m.count; ++i) m.poses[i] = {0.01 * i, -0.02 * i, 0.001 * i};
      },
      [](const msgs::Path& m) {
        CHECK(m.goal_id == 42);
        CHECK(m.status == msgs::PathStatus::valid);
        REQUIRE(m.count == msgs::Path::kMaxPoses);
        for (uint32_t i = 0; i < m.count; ++i) {
          REQUIRE(m.poses[i].x == 0.01 * i);
          REQUIRE(m.poses[i].y == -0.02 * i);
          REQUIRE(m.poses[i].theta == 0.001 * i);
        }
      });
  round_trip<msgs::NavStatus>(
      topics::kNavStatus,
      [](msgs::NavStatus& m) {
        m.goal_id = 7;
        m.state = msgs::NavState::final_approach;
        m.distance_to_goal = 0.4;
        m.heading_error = -0.1;
        m.recoveries = 3;
      },
      [](const msgs::NavStatus& m) {
        CHECK(m.goal_id == 7);
        CHECK(m.state == msgs::NavState::final_approach);
        CHECK(m.distance_to_goal == 0.4);
        CHECK(m.heading_error == -0.1);
        CHECK(m.recoveries == 3);
      });
  round_trip<msgs::SafetyStatus>(
      topics::kSafetyStatus,
      [](msgs::SafetyStatus& m) {
        m.state = msgs::SafetyState::limiting;
        m.reason = msgs::SafetyReason::dynamic_near;
        m.scale = 0.6;
        m.min_clearance = 0.12;
        m.vx = 0.3;
        m.vy = 0.0;
        m.w = 0.2;
        m.active_faults = 0x81;
      },
      [](const msgs::SafetyStatus& m) {
        CHECK(m.state == msgs::SafetyState::limiting);
        CHECK(m.reason == msgs::SafetyReason::dynamic_near);
        CHECK(m.scale == 0.6);
        CHECK(m.min_clearance == 0.12);
        CHECK(m.vx == 0.3);
        CHECK(m.vy == 0.0);
        CHECK(m.w == 0.2);
        CHECK(m.active_faults == 0x81);
      });
  round_trip<msgs::MissionEvent>(
      topics::kMissionEvent,
      [](msgs::MissionEvent& m) {
        m.kind = msgs::MissionEventKind::announcement;
        m.cabinet = 4;
        msgs::copy_text(m.text, "I arrived at cabinet 4");
      },
      [](const msgs::MissionEvent& m) {
        CHECK(m.kind == msgs::MissionEventKind::announcement);
        CHECK(m.cabinet == 4);
        CHECK(std::string(m.text) == "I arrived at cabinet 4");
      });
  round_trip<msgs::ThreadHealth>(
      topics::kHealth,
      [](msgs::ThreadHealth& m) {
        msgs::copy_text(m.name, "safety");
        m.realtime = true;
        m.cycles = 1000;
        m.deadline_misses = 2;
        m.skipped_cycles = 1;
        m.wakeup_p50_ns = 10;
        m.wakeup_p99_ns = 20;
        m.wakeup_max_ns = 30;
        m.exec_p50_ns = 40;
        m.exec_p99_ns = 50;
        m.exec_max_ns = 60;
      },
      [](const msgs::ThreadHealth& m) {
        CHECK(std::string(m.name) == "safety");
        CHECK(m.realtime);
        CHECK(m.cycles == 1000);
        CHECK(m.deadline_misses == 2);
        CHECK(m.skipped_cycles == 1);
        CHECK(m.wakeup_p50_ns == 10);
        CHECK(m.wakeup_p99_ns == 20);
        CHECK(m.wakeup_max_ns == 30);
        CHECK(m.exec_p50_ns == 40);
        CHECK(m.exec_p99_ns == 50);
        CHECK(m.exec_max_ns == 60);
      });
}

namespace {
constexpr msgs::Topic<msgs::Odometry> kTestState{"test/state"};
constexpr msgs::Topic<msgs::MissionEvent> kTestEvents{"test/events"};
constexpr msgs::Topic<msgs::LaserScan> kTestScan{"test/scan"};

void publish_odom(rt::Publisher<msgs::Odometry>& pub, double x, Nanos stamp) {
  msgs::Odometry m;
  m.x = x;
  m.header.stamp_ns = stamp;
  REQUIRE(pub.publish(m));
}
void publish_event(rt::Publisher<msgs::MissionEvent>& pub, int cabinet) {
  msgs::MissionEvent m;
  m.cabinet = cabinet;
  REQUIRE(pub.publish(m));
}
}  // namespace

TEST_CASE("bus: a latest-value subscriber keeps the newest and counts the samples it never saw", "[bus]") {
  rt::Publisher<msgs::Odometry> pub(test_bus(), kTestState);
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kTestState);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  CHECK(sub.latest() == nullptr);
  CHECK_FALSE(sub.has_data());
  CHECK_FALSE(sub.update());

  publish_odom(pub, 1.0, 100);
  CHECK(sub.has_data());
  REQUIRE(sub.update());
  CHECK(sub.latest()->x == 1.0);
  CHECK(sub.missed() == 0);

  for (int i = 2; i <= 5; ++i) publish_odom(pub, i, 100 * i);
  REQUIRE(sub.update());
  CHECK(sub.latest()->x == 5.0);
  CHECK(sub.latest()->header.seq == 5);
  CHECK(sub.received() == 2);
  CHECK(sub.missed() == 3);  // 2, 3, 4 were overwritten in the depth-1 queue

  // Nothing new: the latest sample stays.
  CHECK_FALSE(sub.update());
  CHECK(sub.latest()->x == 5.0);

  // A subscriber that joins late gets the current value (publisher history 1).
  rt::Subscriber<msgs::Odometry> late(test_bus(), kTestState);
  REQUIRE(rt::wait_subscribed({&late}, 5000));
  REQUIRE(late.update());
  CHECK(late.latest()->x == 5.0);
  CHECK(late.missed() == 0);
}

TEST_CASE("bus: every sample names its publisher; accept_only refuses the others unread", "[bus]") {
  rt::Publisher<msgs::Odometry> trusted(test_bus(), kTestState);
  rt::Publisher<msgs::Odometry> stranger(test_bus(), kTestState);
  CHECK(trusted.origin() != rt::kAnyOrigin);
  CHECK(trusted.origin() != stranger.origin());
  rt::Subscriber<msgs::Odometry> all(test_bus(), kTestState, rt::QueueKind::queued, 16);
  rt::Subscriber<msgs::Odometry> only(test_bus(), kTestState, rt::QueueKind::queued, 16);
  only.accept_only(trusted.origin());
  REQUIRE(rt::wait_subscribed({&all, &only}, 5000));

  publish_odom(trusted, 1.0, 100);
  publish_odom(stranger, 66.0, 200);
  publish_odom(trusted, 2.0, 300);
  publish_odom(stranger, 77.0, 400);
  std::vector<std::pair<double, rt::Origin>> heard;
  CHECK(all.drain_from([&](const msgs::Odometry& m, rt::Origin from) { heard.emplace_back(m.x, from); }) == 4);
  REQUIRE(heard.size() == 4);
  CHECK(heard[0] == std::make_pair(1.0, trusted.origin()));
  CHECK(heard[1] == std::make_pair(66.0, stranger.origin()));
  CHECK(all.refused() == 0);

  std::vector<double> taken;
  CHECK(only.drain([&](const msgs::Odometry& m) { taken.push_back(m.x); }) == 2);
  CHECK(taken == std::vector<double>{1.0, 2.0});
  CHECK(only.refused() == 2);
  CHECK(only.latest()->x == 2.0);  // a refused sample never becomes the latest
  publish_odom(stranger, 88.0, 500);
  CHECK_FALSE(only.update());
  CHECK(only.latest()->x == 2.0);
  CHECK(only.refused() == 3);
}

TEST_CASE("bus: a queued subscriber delivers every sample in order, gaps counted on overflow", "[bus]") {
  rt::Publisher<msgs::MissionEvent> pub(test_bus(), kTestEvents);
  publish_event(pub, 0);  // before the subscriber: a queued subscriber asks for no history
  rt::Subscriber<msgs::MissionEvent> sub(test_bus(), kTestEvents, rt::QueueKind::queued, 8);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  CHECK_FALSE(sub.has_data());

  for (int i = 1; i <= 5; ++i) publish_event(pub, i);
  std::vector<int> seen;
  CHECK(sub.drain([&](const msgs::MissionEvent& e) { seen.push_back(e.cabinet); }) == 5);
  CHECK(seen == std::vector<int>{1, 2, 3, 4, 5});
  CHECK(sub.latest()->cabinet == 5);
  CHECK(sub.missed() == 0);  // seq 1 (the event before subscribing) was never ours to miss

  // 12 more into a queue of 8: the 4 oldest are dropped, and the gap is counted.
  for (int i = 6; i <= 17; ++i) publish_event(pub, i);
  seen.clear();
  CHECK(sub.drain([&](const msgs::MissionEvent& e) { seen.push_back(e.cabinet); }) == 8);
  CHECK(seen == std::vector<int>{10, 11, 12, 13, 14, 15, 16, 17});
  CHECK(sub.missed() == 4);
  CHECK(sub.received() == 13);
  CHECK(sub.drain([](const msgs::MissionEvent&) {}) == 0);
}

TEST_CASE("bus: age() tells stale data", "[bus]") {
  rt::Publisher<msgs::Odometry> pub(test_bus(), kTestState);
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kTestState);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  CHECK(sub.age(1'000'000) == rt::kNever);  // nothing yet: older than any limit
  publish_odom(pub, 1.0, 5'000'000);
  REQUIRE(sub.update());
  CHECK(sub.age(5'000'000) == 0);
  CHECK(sub.age(5'150'000) == 150'000);
  const Nanos limit = 100'000;
  CHECK(sub.age(5'050'000) <= limit);
  CHECK(sub.age(5'150'000) > limit);
  publish_odom(pub, 2.0, 5'140'000);
  REQUIRE(sub.update());
  CHECK(sub.age(5'150'000) == 10'000);
}

TEST_CASE("bus: publish_in_place fills the loaned chunk and the reader holds it", "[bus]") {
  rt::Publisher<msgs::LaserScan> pub(test_bus(), kTestScan);
  rt::Subscriber<msgs::LaserScan> sub(test_bus(), kTestScan);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  CHECK(pub.has_subscribers());
  REQUIRE(pub.publish_in_place([](msgs::LaserScan& s) {
    s.header.stamp_ns = 77;
    s.count = 3;
    s.ranges[2] = 1.25f;
  }));
  REQUIRE(sub.update());
  const msgs::LaserScan* first = sub.latest();
  CHECK(first->header.seq == 1);
  CHECK(first->header.stamp_ns == 77);
  CHECK(first->count == 3);
  CHECK(first->ranges[2] == 1.25f);
  CHECK(first->ranges[0] == 0.0f);  // default-constructed in the chunk
  CHECK_FALSE(sub.update());
  CHECK(sub.latest() == first);  // same chunk, no copy
  REQUIRE(pub.publish_in_place([](msgs::LaserScan& s) { s.count = 9; }));
  REQUIRE(sub.update());
  CHECK(sub.latest()->count == 9);
  CHECK(sub.latest()->header.seq == 2);
  CHECK(pub.sequence() == 2);
  CHECK(pub.failures() == 0);
}

TEST_CASE("bus: a publisher restart (sequence back to 1) is not a gap", "[bus]") {
  rt::Subscriber<msgs::Odometry> sub(test_bus(), kTestState, rt::QueueKind::queued, 16);
  {
    rt::Publisher<msgs::Odometry> pub(test_bus(), kTestState);
    REQUIRE(rt::wait_subscribed({&sub}, 5000));
    for (int i = 0; i < 3; ++i) publish_odom(pub, i, 0);
  }
  rt::Publisher<msgs::Odometry> again(test_bus(), kTestState);
  REQUIRE(rt::wait_subscribed({&sub}, 5000));
  publish_odom(again, 10, 0);
  std::vector<uint64_t> seqs;
  sub.drain([&](const msgs::Odometry& m) { seqs.push_back(m.header.seq); });
  CHECK(seqs == std::vector<uint64_t>{1, 2, 3, 1});
  CHECK(sub.missed() == 0);
}

#ifndef PICOPILOT_TEST_IN_PROCESS
TEST_CASE("bus: a second RouDi is refused with a clear error", "[bus]") {
  test_bus();  // our RouDi runs
  const auto holder = rt::lock_holder(rt::roudi_lock_path());
  REQUIRE(holder);
  CHECK(*holder == "held by this process");

  auto second = rt::Bus::start(rt::BusMode::embedded, "picopilot_second");
  REQUIRE_FALSE(second.ok());
  CHECK_THAT(
      second.error(),
      Catch::StartsWith(
          "bus: another iceoryx RouDi is running on this machine (/tmp/iox-unique-roudi.lock held by this process)"));
  CHECK_THAT(second.error(), Catch::EndsWith("stop it or use --bus external"));

  auto twice = rt::Bus::start(rt::BusMode::external, "picopilot_second");
  REQUIRE_FALSE(twice.ok());
  CHECK(twice.error() == "bus: a Bus already exists in this process (one per process)");

  auto same_name = rt::Bus::start(rt::BusMode::external, "picopilot_rt_test");
  REQUIRE_FALSE(same_name.ok());
  CHECK_THAT(same_name.error(), Catch::Contains("already connected to iceoryx as 'picopilot_rt_test'"));

  auto bad = rt::Bus::start(rt::BusMode::embedded, "no/slashes");
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error(), Catch::StartsWith("bus: invalid application name 'no/slashes'"));
}
#endif

TEST_CASE("bus: mode names", "[bus]") {
  CHECK(rt::parse_bus_mode("embedded") == rt::BusMode::embedded);
  CHECK(rt::parse_bus_mode("external") == rt::BusMode::external);
  CHECK_FALSE(rt::parse_bus_mode("shared"));
  CHECK(std::string(rt::to_string(rt::BusMode::external)) == "external");
  CHECK(std::string(rt::to_string(rt::BusMode::in_process)) == "in_process");
  CHECK_FALSE(rt::parse_bus_mode("in_process"));  // chosen by code, never by --bus
  CHECK(test_bus().mode() == kTestBusMode);
  CHECK(rt::process_bus_mode() == kTestBusMode);
}

TEST_CASE("bus: a destroyed publisher's history never reaches a later subscriber", "[bus]") {
  for (int round = 0; round < 3; ++round) {
    {
      rt::Publisher<msgs::Odometry> old(test_bus(), kTestState);
      publish_odom(old, 99.0, 1);
    }
    rt::Publisher<msgs::Odometry> pub(test_bus(), kTestState);
    rt::Subscriber<msgs::Odometry> sub(test_bus(), kTestState);
    REQUIRE(rt::wait_subscribed({&sub}, 5000));
    CHECK_FALSE(sub.update());
    publish_odom(pub, 1.0, 2);
    REQUIRE(sub.update());
    CHECK(sub.latest()->x == 1.0);
  }
}
