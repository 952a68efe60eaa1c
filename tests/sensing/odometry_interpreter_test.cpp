// OdometryInterpreter: deltas in the previous robot frame, heading wrap-around, jump handling.
#include "sensing/odometry_interpreter.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pp;
using namespace pp::sensing;

namespace {

msgs::Odometry reading(double t_s, double x, double y, double theta) {
  msgs::Odometry o;
  o.header.stamp_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
  o.x = x;
  o.y = y;
  o.theta = theta;
  return o;
}

}  // namespace

TEST_CASE("the first reading is the reference and starts the clean pose", "[odometry]") {
  OdometryInterpreter odo;
  const OdometryStep s = odo.update(reading(1.0, 0.5, -0.2, 0.3));
  CHECK(s.status == OdometryStatus::kFirst);
  CHECK_FALSE(s.integrated());
  CHECK(s.clean.x == 0.5);
  CHECK(s.clean.y == -0.2);
  CHECK(s.clean.theta == Approx(0.3).margin(1e-12));
}

TEST_CASE("deltas are expressed in the previous robot frame", "[odometry]") {
  OdometryInterpreter odo;
  odo.update(reading(0.0, 1.0, 1.0, kPi / 2));
  // Facing +y in the odometry frame, a move of +0.02 in y is a move forward.
  const OdometryStep s = odo.update(reading(0.1, 1.0, 1.02, kPi / 2 + 0.05));
  REQUIRE(s.status == OdometryStatus::kOk);
  CHECK(s.dt == Approx(0.1));
  CHECK(s.delta.x == Approx(0.02).margin(1e-12));
  CHECK(s.delta.y == Approx(0.0).margin(1e-12));
  CHECK(s.delta.theta == Approx(0.05).margin(1e-12));
  CHECK(s.clean.x == Approx(1.0).margin(1e-12));
  CHECK(s.clean.y == Approx(1.02).margin(1e-12));
  CHECK(s.clean.theta == Approx(kPi / 2 + 0.05).margin(1e-12));
}

TEST_CASE("heading wrap at +-pi: 3.1 to -3.1 is a small positive rotation", "[odometry]") {
  OdometryInterpreter odo;
  odo.update(reading(0.0, 0.0, 0.0, 3.1));
  const OdometryStep s = odo.update(reading(0.1, 0.0, 0.0, -3.1));
  REQUIRE(s.status == OdometryStatus::kOk);  // 0.083 rad in 0.1 s is well within 1.2 rad/s
  CHECK(s.delta.theta == Approx(2.0 * kPi - 6.2).margin(1e-12));
  CHECK(s.delta.theta > 0.0);
  CHECK(s.clean.theta == Approx(-3.1).margin(1e-12));
  // And back the other way.
  const OdometryStep back = odo.update(reading(0.2, 0.0, 0.0, 3.12));
  REQUIRE(back.status == OdometryStatus::kOk);
  CHECK(back.delta.theta == Approx(-(2.0 * kPi - 6.22)).margin(1e-12));
  CHECK(odometry_delta({0, 0, -3.1}, {0, 0, 3.1}).theta == Approx(-(2.0 * kPi - 6.2)).margin(1e-12));
}

TEST_CASE("a jump is flagged, not integrated, and the base continues from its new pose", "[odometry]") {
  OdometryInterpreter odo;  // 0.5 m/s and 1.2 rad/s with margin 2 and slack 5 mm / 5 mrad
  odo.update(reading(0.0, 0.0, 0.0, 0.0));
  REQUIRE(odo.update(reading(0.1, 0.05, 0.0, 0.0)).status == OdometryStatus::kOk);
  // 1 m in 0.1 s: a teleport.
  OdometryStep s = odo.update(reading(0.2, 1.05, 0.0, 0.0));
  CHECK(s.status == OdometryStatus::kJump);
  CHECK_FALSE(s.integrated());
  CHECK(s.clean.x == Approx(0.05).margin(1e-12));
  // The next reading moves 0.05 from the jumped pose: integrated from there.
  s = odo.update(reading(0.3, 1.10, 0.0, 0.0));
  CHECK(s.status == OdometryStatus::kOk);
  CHECK(s.delta.x == Approx(0.05).margin(1e-12));
  CHECK(s.clean.x == Approx(0.10).margin(1e-12));
  CHECK(odo.clean_pose().x == Approx(0.10).margin(1e-12));
  // A turn of 0.5 rad in 0.1 s (5 rad/s) is a jump too.
  s = odo.update(reading(0.4, 1.10, 0.0, 0.5));
  CHECK(s.status == OdometryStatus::kJump);
  CHECK(s.clean.theta == Approx(0.0).margin(1e-12));
  CHECK(odo.counters().jumps == 2);
  CHECK(odo.counters().readings == 5);
}

TEST_CASE("the jump threshold is max speed times margin per dt plus slack", "[odometry]") {
  // Allowed in 0.1 s: 0.5 * 2 * 0.1 + 0.005 = 0.105 m and 1.2 * 2 * 0.1 + 0.005 = 0.245 rad.
  OdometryInterpreter odo;
  odo.update(reading(0.0, 0.0, 0.0, 0.0));
  CHECK(odo.update(reading(0.1, 0.0, 0.104, 0.0)).status == OdometryStatus::kOk);
  CHECK(odo.update(reading(0.2, 0.0, 0.104 + 0.106, 0.0)).status == OdometryStatus::kJump);
  OdometryInterpreter turn;
  turn.update(reading(0.0, 0.0, 0.0, 0.0));
  CHECK(turn.update(reading(0.1, 0.0, 0.0, -0.244)).status == OdometryStatus::kOk);
  CHECK(turn.update(reading(0.2, 0.0, 0.0, -0.244 - 0.246)).status == OdometryStatus::kJump);
}

TEST_CASE("dt <= 0 is flagged and the reference is kept", "[odometry]") {
  OdometryInterpreter odo;
  odo.update(reading(1.0, 0.0, 0.0, 0.0));
  OdometryStep s = odo.update(reading(1.0, 0.01, 0.0, 0.0));
  CHECK(s.status == OdometryStatus::kNonMonotonicStamp);
  s = odo.update(reading(0.9, 0.02, 0.0, 0.0));
  CHECK(s.status == OdometryStatus::kNonMonotonicStamp);
  CHECK(s.clean.x == 0.0);
  s = odo.update(reading(1.1, 0.03, 0.0, 0.0));
  CHECK(s.status == OdometryStatus::kOk);
  CHECK(s.dt == Approx(0.1));
  CHECK(s.delta.x == Approx(0.03).margin(1e-12));  // from the kept reference at 1.0 s
  CHECK(odo.counters().non_monotonic_stamps == 2);
}

TEST_CASE("a NaN reading is a jump and does not poison the clean pose", "[odometry]") {
  OdometryInterpreter odo;
  odo.update(reading(0.0, 0.0, 0.0, 0.0));
  CHECK(odo.update(reading(0.1, std::nan(""), 0.0, 0.0)).status == OdometryStatus::kJump);
  const OdometryStep s = odo.update(reading(0.2, 0.02, 0.0, 0.0));
  CHECK(s.status == OdometryStatus::kOk);
  CHECK(s.clean.x == Approx(0.02).margin(1e-12));
}

TEST_CASE("the clean pose integrates a square drive exactly", "[odometry]") {
  OdometryInterpreter odo;
  double t = 0.0;
  odo.update(reading(t, 0.0, 0.0, 0.0));
  Pose2 truth{0.0, 0.0, 0.0};
  for (int leg = 0; leg < 4; ++leg) {
    for (int i = 0; i < 30; ++i) {  // 1 m straight at 0.3 m/s
      truth = compose(truth, {1.0 / 30.0, 0.0, 0.0});
      t += 1.0 / 9.0;
      REQUIRE(odo.update(reading(t, truth.x, truth.y, truth.theta)).integrated());
    }
    for (int i = 0; i < 15; ++i) {  // a quarter turn in place at 0.94 rad/s
      truth = compose(truth, {0.0, 0.0, kPi / 30.0});
      t += 1.0 / 9.0;
      REQUIRE(odo.update(reading(t, truth.x, truth.y, truth.theta)).integrated());
    }
  }
  CHECK(odo.clean_pose().x == Approx(0.0).margin(1e-9));
  CHECK(odo.clean_pose().y == Approx(0.0).margin(1e-9));
  CHECK(std::fabs(wrap_angle(odo.clean_pose().theta)) < 1e-9);
}
