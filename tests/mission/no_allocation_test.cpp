// No heap allocation in the missions' per-cycle step: this executable replaces the global operator
// new/delete with counting versions (so it is its own test binary) and counts only inside step().
#include <catch2/catch.hpp>
#include <memory>

#include "../support/allocation_counter.hpp"
#include "hospital_harness.hpp"
#include "map/escape_generator.hpp"
#include "mini_world.hpp"
#include "mission/escape_mission.hpp"
#include "mission/hospital_mission.hpp"

using pp::test::g_allocations;
using pp::test::g_counting;

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

TEST_CASE("no allocation: EscapeMission::step through a whole escape, both strategies") {
  for (EscapeStrategy strategy : {EscapeStrategy::gap, EscapeStrategy::wall_follow}) {
    const map::GeneratedRoom room = map::generate_escape_room(3);
    EscapeConfig cfg;
    cfg.strategy = strategy;
    auto mission = std::make_unique<EscapeMission>(cfg);
    Pose2 pose = room.start;
    long steps = 0;
    g_allocations = 0;
    bool success = false;
    for (int k = 0; k < 2400 && !success; ++k) {
      msgs::LaserScan scan = cast_scan(room.map.walls, pose, 0.01, k + 1);
      scan.header.stamp_ns = (k + 1) * 50'000'000LL;
      const Pose2 o = compose(inverse(room.start), pose);
      msgs::Odometry odom;
      odom.x = o.x;
      odom.y = o.y;
      odom.theta = o.theta;
      g_counting = true;
      const EscapeOutput& out = mission->step(scan.header.stamp_ns, scan, odom);
      g_counting = false;
      ++steps;
      success = out.status == MissionStatus::success;
      pose = integrate(pose, out.twist, 0.05);
    }
    INFO("strategy " << to_string(strategy));
    CHECK(success);
    CHECK(steps > 100);
    CHECK(g_allocations == 0);
  }
}

TEST_CASE("no allocation: HospitalMission::step through localizing, nudges, lost localization and no route") {
  auto created = HospitalMission::create(small_hospital(), {2, 0, 1});
  REQUIRE(created.ok());
  HospitalMission mission = std::move(created.value());
  FakeNav nav;
  Pose2 pose{0.5, 0.5, 0.3};
  g_allocations = 0;
  int announcements = 0;
  for (int k = 0; k < 6000 && mission.state() != HospitalState::done; ++k) {
    const double t = k * 0.1;
    HospitalInput in;
    in.now_ns = static_cast<int64_t>(k) * 100'000'000LL;
    in.pose_valid = true;
    in.pose.x = pose.x;
    in.pose.y = pose.y;
    in.pose.theta = pose.theta;
    in.pose.converged = t > 3.0 && !(t > 20.0 && t < 25.0);  // late convergence, then lost for 5 s
    nav.no_route = t > 40.0 && t < 60.0;
    in.nav = nav.status;
    in.front_check = t > 80.0;  // fails (nudges) for the first visits
    g_counting = true;
    const HospitalOutput& out = mission.step(in);
    g_counting = false;
    for (const auto& e : out.events) announcements += e.kind == msgs::MissionEventKind::announcement;
    if (out.has_command) {
      pose.theta = wrap_angle(pose.theta + out.command.w * 0.1);
      nav.status.goal_id = out.goal.id;
    } else {
      nav.step(out.goal, pose, 0.1);
    }
  }
  CHECK(mission.state() == HospitalState::done);
  CHECK(announcements == 3);
  CHECK(g_allocations == 0);
}
