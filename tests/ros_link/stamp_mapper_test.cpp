// StampMapper: the robot's clock may be anywhere; what counts is the offset of the fastest
// deliveries, what is far from it is refused, and a lasting shift is a clock jump to follow.
#include "ros_link/stamp_mapper.hpp"

#include <catch2/catch.hpp>

namespace pp::ros_link {
namespace {

constexpr int64_t kMs = 1'000'000;
constexpr int64_t kSecond = 1'000'000'000;
// The robot's wall clock is 1.7e18 ns (2023) ahead of our monotonic clock.
constexpr int64_t kRobotAhead = 1'700'000'000 * kSecond;

}  // namespace

TEST_CASE("stamps map to the receipt minus the latency above the fastest delivery") {
  StampMapper m;
  // Measured at t, delivered 3 ms later; then one with 10 ms latency.
  MappedStamp a = m.map(kRobotAhead + 100 * kMs, 103 * kMs);
  REQUIRE(a.refusal == Refusal::none);
  CHECK(a.stamp_ns == 103 * kMs);  // the first delivery is the reference
  MappedStamp b = m.map(kRobotAhead + 133 * kMs, 143 * kMs);
  REQUIRE(b.refusal == Refusal::none);
  CHECK(b.stamp_ns == 136 * kMs);                             // 7 ms older than its receipt
  MappedStamp c = m.map(kRobotAhead + 166 * kMs, 167 * kMs);  // faster: a new reference
  REQUIRE(c.refusal == Refusal::none);
  CHECK(c.stamp_ns == 167 * kMs);
  CHECK(m.offset_ns() == 1 * kMs - kRobotAhead);
  // Never later than the receipt.
  MappedStamp d = m.map(kRobotAhead + 200 * kMs, 200 * kMs);
  CHECK(d.stamp_ns <= 200 * kMs);
}

TEST_CASE("a message stamped 10 s in the past or the future is refused; the stream goes on") {
  StampMapper m;
  int64_t t = 1 * kSecond;
  REQUIRE(m.map(kRobotAhead + t, t + kMs).refusal == Refusal::none);
  t += 33 * kMs;
  CHECK(m.map(kRobotAhead + t - 10 * kSecond, t + kMs).refusal == Refusal::stale_stamp);
  t += 33 * kMs;
  CHECK(m.map(kRobotAhead + t + 10 * kSecond, t + kMs).refusal == Refusal::future_stamp);
  t += 33 * kMs;
  MappedStamp good = m.map(kRobotAhead + t, t + 2 * kMs);
  CHECK(good.refusal == Refusal::none);
  CHECK(good.stamp_ns == t + kMs);
}

TEST_CASE("the robot's clock jumping: refused for stamp_reanchor, then followed") {
  StampLimits limits;
  limits.reanchor_ns = 2 * kSecond;
  StampMapper m(limits);
  int64_t t = 0;
  for (; t < 1 * kSecond; t += 33 * kMs) REQUIRE(m.map(kRobotAhead + t, t + kMs).refusal == Refusal::none);
  // The robot's clock steps back by 30 s (an NTP correction): every message shows it.
  const int64_t jumped = kRobotAhead - 30 * kSecond;
  int refused = 0;
  bool reanchored = false;
  for (; t < 4 * kSecond && !reanchored; t += 33 * kMs) {
    const MappedStamp s = m.map(jumped + t, t + kMs);
    if (s.refusal != Refusal::none) ++refused;
    reanchored = s.reanchored;
  }
  REQUIRE(reanchored);
  CHECK(refused >= 59);  // 2 s of messages at 30 Hz
  CHECK(refused <= 62);
  const MappedStamp after = m.map(jumped + t, t + kMs);
  CHECK(after.refusal == Refusal::none);
  CHECK(after.stamp_ns == t + kMs);
}

TEST_CASE("a single bad publisher among good messages never re-anchors the clock") {
  StampMapper m;
  int64_t t = 0;
  for (int i = 0; i < 200; ++i, t += 33 * kMs) {
    REQUIRE(m.map(kRobotAhead + t, t + kMs).refusal == Refusal::none);
    const MappedStamp bad = m.map(kRobotAhead + t - 10 * kSecond, t + 2 * kMs);
    REQUIRE(bad.refusal == Refusal::stale_stamp);
    REQUIRE_FALSE(bad.reanchored);
  }
}

TEST_CASE("slow drift between the clocks is followed by the sliding minimum") {
  StampMapper m;
  // The robot's clock runs 100 ppm slow: over 100 s our receipts drift 10 ms per 100 s... x10.
  int64_t t = 0;
  for (; t < 100 * kSecond; t += 33 * kMs) {
    const int64_t robot = kRobotAhead + t - t / 1000;  // 1000 ppm: 100 ms over 100 s
    REQUIRE(m.map(robot, t + kMs).refusal == Refusal::none);
  }
  // Latency stays 1 ms: the mapped stamp is within a window's drift (5 ms) of the measurement.
  const int64_t robot = kRobotAhead + t - t / 1000;
  const MappedStamp s = m.map(robot, t + kMs);
  CHECK(s.stamp_ns >= t + kMs - 12 * kMs);
}

TEST_CASE("an unstamped message gets its receipt time") {
  StampMapper m;
  const MappedStamp s = m.map(0, 5 * kSecond);
  CHECK(s.refusal == Refusal::none);
  CHECK(s.unstamped);
  CHECK(s.stamp_ns == 5 * kSecond);
  CHECK_FALSE(m.anchored());
}

}  // namespace pp::ros_link
