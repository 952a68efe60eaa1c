// The hospital state machine with scripted inputs: convergence before any goal, cabinets in order,
// announcements only after arrival in the square facing the cabinet, bounded nudges, lost
// localization, no route, blocked, the idle rule, and target formulation.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "hospital_harness.hpp"
#include "map/map.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

HospitalLoop make_loop(const std::vector<int>& order, const HospitalConfig& cfg = {}) {
  auto m = HospitalMission::create(small_hospital(), order, cfg);
  REQUIRE(m.ok());
  return HospitalLoop(std::move(m.value()), order);
}

std::vector<int> announced(const HospitalLoop& loop) {
  std::vector<int> v;
  for (const Record& r : loop.log)
    for (const auto& e : r.out.events)
      if (e.kind == msgs::MissionEventKind::announcement) v.push_back(e.cabinet);
  return v;
}

}  // namespace

TEST_CASE("hospital: no goal before the pose estimate has converged and held") {
  HospitalLoop loop = make_loop({2, 0, 1});
  loop.converged = false;
  loop.run_until(10.0);
  for (const Record& r : loop.log) {
    CHECK_FALSE(r.out.goal.active);
    CHECK(r.state == HospitalState::localizing);
    REQUIRE(r.out.has_command);
    CHECK(r.out.command.vx == 0.0);
    CHECK(r.out.command.vy == 0.0);
    CHECK(std::fabs(r.out.command.w) == Approx(0.4));
    CHECK(r.out.command.source == msgs::CommandSource::mission);
  }
  CHECK(loop.log.front().out.events[0].text ==
        std::string("[hospital] localizing: waiting for the pose estimate to converge before any goal "
                    "(order: 2, 0, 1)"));
  // A brief convergence (0.5 s < 1.0 s hold) that is lost again starts nothing.
  loop.converged = true;
  loop.run_until(10.5);
  loop.converged = false;
  loop.run_until(12.0);
  for (const Record& r : loop.log) CHECK_FALSE(r.out.goal.active);
  // Converged from t = 12.0: the first goal comes with the first step at or after 13.0.
  loop.converged = true;
  loop.run_until(12.95);
  CHECK_FALSE(loop.log.back().out.goal.active);
  CHECK(loop.log.back().out.has_command);
  CHECK(loop.log.back().out.command.w == 0.0);  // holding still while the estimate proves stable
  loop.step();
  const Record& first = loop.log.back();
  CHECK(first.t == Approx(13.0));
  REQUIRE(first.out.goal.active);
  CHECK(first.state == HospitalState::navigating);
  CHECK(first.out.goal.x == Approx(2.8));
  CHECK(first.out.goal.y == Approx(3.2));
  CHECK(first.out.goal.theta == Approx(0.0).margin(1e-12));
  REQUIRE(first.out.events.size() == 2);
  CHECK(std::string(first.out.events[1].text) == "[hospital] cabinet 2 (1/3): navigating to (2.80, 3.20, 0.00)");
}

TEST_CASE("hospital: an estimate that never says converged, or no estimate at all, starts nothing") {
  HospitalLoop loop = make_loop({0});
  loop.pose_valid = false;
  loop.run_until(60.0);
  for (const Record& r : loop.log) CHECK_FALSE(r.out.goal.active);
  CHECK(contains(loop.texts(), "[hospital] still localizing after 30 s"));
}

TEST_CASE("hospital: visits the cabinets in the given order, announcing only after arrival in the square facing") {
  HospitalLoop loop = make_loop({2, 0, 1});
  loop.run_until(200.0);
  REQUIRE(loop.mission.state() == HospitalState::done);
  CHECK(loop.log.back().out.status == MissionStatus::success);
  CHECK(announced(loop) == std::vector<int>{2, 0, 1});
  CHECK(loop.mission.visited() == 3);
  const map::Map m = small_hospital();
  const std::vector<int> order{2, 0, 1};
  uint64_t last_id = 0;
  bool arrived_for_current = false;
  for (std::size_t k = 0; k < loop.log.size(); ++k) {
    const Record& r = loop.log[k];
    // Goal ids never go back; an active goal is always the current cabinet's target.
    CHECK(r.out.goal.id >= last_id);
    last_id = r.out.goal.id;
    if (r.out.goal.active) {
      REQUIRE(r.order_index < 3);
      const Pose2& want = m.cabinets[order[r.order_index]].target;
      CHECK(r.out.goal.x == Approx(want.x));
      CHECK(r.out.goal.y == Approx(want.y));
    }
    if (r.nav == msgs::NavState::arrived) arrived_for_current = true;
    for (const auto& e : r.out.events) {
      if (e.kind != msgs::MissionEventKind::announcement) continue;
      const map::Cabinet& cab = m.cabinets[e.cabinet];
      CHECK(arrived_for_current);
      CHECK(map::in_visit_square(cab, position(r.pose)));
      CHECK(std::fabs(wrap_angle(r.pose.theta - cab.target.theta)) <= 0.12);
      CHECK(std::string(e.text) == "I arrived at cabinet " + std::to_string(e.cabinet));
      CHECK(e.cabinet == order[r.order_index]);
      arrived_for_current = false;
    }
    // Every change of the decision state comes with an event.
    if (k > 0 && r.state != loop.log[k - 1].state) CHECK_FALSE(r.out.events.empty());
  }
  CHECK(contains(loop.texts(), "[hospital] done: all 3 cabinets visited in"));
}

TEST_CASE("hospital: arriving not facing the cabinet is not announced: reposition, then turn in place") {
  HospitalLoop loop = make_loop({1});
  loop.nav.arrive_heading_error = 0.3;  // the controller keeps claiming arrival 0.3 rad off
  loop.run_until(60.0);
  const auto texts = loop.texts();
  CHECK(contains(texts,
                 "cabinet 1 (1/1): not facing the cabinet by the pose estimate (heading error 0.30 rad): repositioning "
                 "(attempt 1)"));
  CHECK(contains(texts, "repositioning (attempt 2)"));
  CHECK_FALSE(contains(texts, "repositioning (attempt 3)"));
  CHECK(contains(texts,
                 "cabinet 1 (1/1): in the square but 0.30 rad off the heading: turning in place to face the cabinet"));
  REQUIRE(announced(loop) == std::vector<int>{1});
  // Announced standing still, facing, after the second reposition.
  int repositions_seen = 0;
  for (std::size_t k = 0; k < loop.log.size(); ++k) {
    const Record& r = loop.log[k];
    for (const auto& e : r.out.events) {
      if (std::string(e.text).find("repositioning") != std::string::npos) ++repositions_seen;
      if (e.kind != msgs::MissionEventKind::announcement) continue;
      CHECK(repositions_seen == 2);
      CHECK(std::fabs(wrap_angle(r.pose.theta - kPi)) < 0.05);
      CHECK(loop.log[k - 1].out.command.w == Approx(0.0).margin(0.01));
    }
  }
}

TEST_CASE("hospital: a failing front check gives three bounded nudges, then the pose estimate decides") {
  HospitalLoop loop = make_loop({0});
  loop.front_check = [](const Pose2&) { return false; };
  loop.run_until(120.0);
  REQUIRE(announced(loop) == std::vector<int>{0});
  const auto texts = loop.texts();
  CHECK(contains(texts, "cabinet 0 (1/1): front check failed for 1.5 s: nudging (1/3)"));
  CHECK(contains(texts, "front check failed: nudging (2/3)"));
  CHECK(contains(texts, "front check failed: nudging (3/3)"));
  CHECK(contains(texts, "front check still failing after 3 nudges: back to the target pose"));
  CHECK(contains(texts, "front check failed after 3 nudges; the pose estimate says in the square and facing"));
  // The nudges turn +a, -2a, +a (a = 0.15 rad/s * 0.4 s) and end where they began.
  double turned = 0.0, most = 0.0;
  int nudge_steps = 0;
  for (const Record& r : loop.log)
    if (r.state == HospitalState::nudging && r.out.has_command) {
      turned += r.out.command.w * loop.dt;
      most = std::max(most, std::fabs(turned));
      nudge_steps += r.out.command.w != 0.0 ? 1 : 0;
      CHECK(std::fabs(r.out.command.w) <= 0.15);
    }
  CHECK(nudge_steps == 16);  // (0.4 + 0.8 + 0.4) s at 10 Hz
  CHECK(turned == Approx(0.0).margin(1e-9));
  CHECK(most == Approx(0.06).margin(1e-9));
  // Bounded: from the first arrival to the announcement well under 20 s.
  double first_arrival = -1.0, announce_t = -1.0;
  for (const Record& r : loop.log) {
    if (first_arrival < 0 && r.state == HospitalState::aligning) first_arrival = r.t;
    for (const auto& e : r.out.events)
      if (e.kind == msgs::MissionEventKind::announcement) announce_t = r.t;
  }
  CHECK(announce_t - first_arrival < 12.0);
}

TEST_CASE("hospital: a front check that passes after a nudge announces from the nudge") {
  HospitalLoop loop = make_loop({0});
  const double target = small_hospital().cabinets[0].target.theta;
  // The laser sees the front as perpendicular only a little left of the estimated heading.
  loop.front_check = [target](const Pose2& p) { return wrap_angle(p.theta - target) > 0.03; };
  loop.run_until(60.0);
  REQUIRE(announced(loop) == std::vector<int>{0});
  bool announced_while_nudging = false;
  for (std::size_t k = 1; k < loop.log.size(); ++k)
    for (const auto& e : loop.log[k].out.events)
      if (e.kind == msgs::MissionEventKind::announcement)
        announced_while_nudging = loop.log[k - 1].state == HospitalState::nudging;
  CHECK(announced_while_nudging);
  CHECK_FALSE(contains(loop.texts(), "back to the target pose"));
}

TEST_CASE("hospital: lost localization mid-run stops, relocalizes and resumes the same cabinet") {
  HospitalLoop loop = make_loop({2, 0});
  loop.run_until(3.0);  // on the way to cabinet 2
  REQUIRE(loop.mission.state() == HospitalState::navigating);
  const uint64_t nav_id = loop.mission.goal_id();
  loop.converged = false;
  const double lost_at = loop.t;
  loop.run_until(lost_at + 0.45);
  CHECK(loop.mission.state() == HospitalState::navigating);  // debounced: 0.5 s
  loop.run_until(lost_at + 0.55);
  REQUIRE(loop.mission.state() == HospitalState::relocalizing);
  CHECK(contains(loop.texts(),
                 "[hospital] cabinet 2 (1/2): localization lost (not converged for 0.5 s): stopping to relocalize"));
  CHECK_FALSE(loop.log.back().out.goal.active);
  CHECK(loop.log.back().out.goal.id > nav_id);
  const Pose2 stopped = loop.pose;
  loop.run_until(lost_at + 8.0);
  for (std::size_t k = loop.log.size() - 50; k < loop.log.size(); ++k) {
    CHECK_FALSE(loop.log[k].out.goal.active);
    CHECK(std::fabs(loop.log[k].out.command.w) == Approx(0.4));
  }
  CHECK(norm(position(loop.pose) - position(stopped)) == 0.0);  // turning in place only
  loop.converged = true;
  const double back_at = loop.t;
  loop.run_until(back_at + 0.95);
  CHECK(loop.mission.state() == HospitalState::relocalizing);
  loop.run_until(back_at + 1.05);
  REQUIRE(loop.mission.state() == HospitalState::navigating);
  CHECK(loop.log.back().out.goal.active);
  CHECK(loop.log.back().out.goal.x == Approx(2.8));
  CHECK(contains(loop.texts(), "relocalized at"));
  loop.run_until(200.0);
  CHECK(announced(loop) == std::vector<int>{2, 0});
}

TEST_CASE("hospital: no route keeps trying, says why, and never stands still for 25 s") {
  HospitalLoop loop = make_loop({1, 2});
  loop.nav.no_route = true;
  loop.run_until(150.0);
  CHECK(loop.mission.state() != HospitalState::done);
  CHECK(loop.log.back().out.status == MissionStatus::running);
  std::set<uint64_t> active_ids;
  for (const Record& r : loop.log)
    if (r.out.goal.active) active_ids.insert(r.out.goal.id);
  CHECK(active_ids.size() >= 30);
  const auto texts = loop.texts();
  CHECK(contains(texts,
                 "cabinet 1 (1/2): no route (attempt 1): the planner finds no path (door closed?); retrying in 3.0 s"));
  CHECK(contains(texts, "no route (attempt 30)"));
  CHECK(contains(texts, "replanning (attempt 31)"));
  CHECK(contains(texts, "standing still for 20 s: small safe move (turning in place)"));
  // Still periods (pose unchanged by more than 5 cm / 0.1 rad) stay under 25 s.
  double since = loop.log.front().t, longest = 0.0;
  Pose2 ref = loop.log.front().pose;
  for (const Record& r : loop.log) {
    if (norm(position(r.pose) - position(ref)) > 0.05 || std::fabs(wrap_angle(r.pose.theta - ref.theta)) > 0.1) {
      ref = r.pose;
      since = r.t;
    }
    longest = std::max(longest, r.t - since);
  }
  CHECK(longest < 25.0);
  // The way opens: the mission carries on.
  loop.nav.no_route = false;
  loop.run_until(300.0);
  CHECK(announced(loop) == std::vector<int>{1, 2});
}

TEST_CASE("hospital: blocked for 10 s asks for a new plan") {
  HospitalLoop loop = make_loop({0});
  loop.run_until(2.0);
  loop.nav.blocked = true;
  const uint64_t id = loop.mission.goal_id();
  loop.run_until(2.0 + 9.8);
  CHECK(loop.mission.goal_id() == id);
  CHECK(contains(loop.texts(), "cabinet 0 (1/1): blocked"));
  loop.run_until(2.0 + 10.5);
  CHECK(loop.mission.goal_id() == id + 1);
  CHECK(contains(loop.texts(), "blocked for 10 s: replanning, navigating to (2.20, 0.60, -1.57)"));
  loop.nav.blocked = false;
  loop.run_until(100.0);
  CHECK(announced(loop) == std::vector<int>{0});
}

TEST_CASE("hospital: create() checks the order and the map's targets") {
  const map::Map m = small_hospital();
  CHECK_FALSE(HospitalMission::create(m, {}).ok());
  auto bad = HospitalMission::create(m, {0, 9});
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() ==
        "hospital mission (map small_hospital (in code)): order[1] = cabinet 9 does not exist (cabinets are 0-2)");
  map::Map moved = m;
  moved.cabinets[0].target.y += 0.5;  // the seed's 0.5 m stand-off: outside the square
  auto outside = HospitalMission::create(moved, {0});
  REQUIRE_FALSE(outside.ok());
  CHECK(outside.error().find("cabinets[0].target is outside the cabinet's visit square") != std::string::npos);
  map::Map turned = m;
  turned.cabinets[1].target.theta += 0.2;
  CHECK_FALSE(HospitalMission::create(turned, {1}).ok());
}

TEST_CASE("hospital: every target is inside its cabinet's visit square (shipped map), the seed's 0.5 m offset is not") {
  auto loaded = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  REQUIRE(loaded.ok());
  const map::Map& m = loaded.value();
  REQUIRE(m.cabinets.size() == 7);
  std::vector<int> all;
  for (int i = 0; i < 7; ++i) all.push_back(i);
  auto mission = HospitalMission::create(m, all);
  REQUIRE(mission.ok());
  for (int i = 0; i < 7; ++i) {
    const map::Cabinet& cab = m.cabinets[i];
    const Pose2& t = mission.value().target(i);
    INFO("cabinet " << i);
    CHECK(map::in_visit_square(cab, position(t)));
    // The centre of the square: half the front length straight out from the front's middle.
    CHECK(norm(position(t) - (cab.front_mid + 0.5 * cab.front_length * cab.outward)) < 1e-9);
    CHECK(std::fabs(wrap_angle(t.theta - std::atan2(-cab.outward.y, -cab.outward.x))) < 1e-9);
    // The original team's target: 0.5 m out from the front, outside a 0.4 m square.
    CHECK_FALSE(map::in_visit_square(cab, cab.front_mid + 0.5 * cab.outward));
  }
  // The in-code map too.
  const map::Map small = small_hospital();
  auto s = HospitalMission::create(small, {0, 1, 2});
  REQUIRE(s.ok());
  for (int i = 0; i < 3; ++i) CHECK(map::in_visit_square(small.cabinets[i], position(s.value().target(i))));
}
