// Test-only harness for HospitalMission: a small map built in code, a fake navigation that drives
// the (estimated = true) pose toward the active goal, and a loop that records what happened.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "map/map.hpp"
#include "mission/hospital_mission.hpp"

namespace pp::mission::test {

// A 0.4 m square cabinet centred at (cx, cy) whose front faces `facing` (0 = +x, pi/2 = +y, ...).
inline map::Cabinet square_cabinet(int index, double cx, double cy, double facing) {
  const double h = 0.2;
  const Vec2 c{cx, cy};
  // Corners counter-clockwise, starting with the front (the side facing `facing`).
  const Vec2 local[4] = {{h, -h}, {h, h}, {-h, h}, {-h, -h}};
  map::Polygon poly;
  for (int k = 0; k < 4; ++k)
    poly.sides.push_back({c + rotate(local[k], facing), c + rotate(local[(k + 1) % 4], facing)});
  return map::make_cabinet(index, poly);
}

// Three cabinets: 0 faces +y, 1 faces +x, 2 faces -x.
inline map::Map small_hospital() {
  map::Map m;
  m.source = "small_hospital (in code)";
  m.cabinets.push_back(square_cabinet(0, 2.2, 0.2, kPi / 2));  // target (2.2, 0.6, -pi/2)
  m.cabinets.push_back(square_cabinet(1, -0.2, 2.2, 0.0));     // target (0.2, 2.2, pi)
  m.cabinets.push_back(square_cabinet(2, 3.2, 3.2, kPi));      // target (2.8, 3.2, 0)
  return m;
}

struct FakeNav {
  bool no_route = false;
  bool blocked = false;
  double arrive_heading_error = 0.0;  // the controller "arrives" this far off the goal heading
  msgs::NavStatus status;

  // Reacts to the goal published on the previous step (one step of latency, like a bus).
  void step(const msgs::NavGoal& goal, Pose2& pose, double dt) {
    status.goal_id = goal.id;
    if (!goal.active) {
      status.state = msgs::NavState::idle;
      return;
    }
    if (no_route) {
      status.state = msgs::NavState::no_route;
      return;
    }
    if (blocked) {
      status.state = msgs::NavState::blocked;
      return;
    }
    const Vec2 d = Vec2{goal.x, goal.y} - position(pose);
    const double dist = norm(d);
    const double step = std::min(dist, 0.5 * dt);
    if (dist > 1e-9) {
      pose.x += step * d.x / dist;
      pose.y += step * d.y / dist;
    }
    const double want = wrap_angle(goal.theta + arrive_heading_error);
    const double e = wrap_angle(want - pose.theta);
    pose.theta = wrap_angle(pose.theta + std::clamp(e, -1.0 * dt, 1.0 * dt));
    const double left = norm(Vec2{goal.x, goal.y} - position(pose));
    status.distance_to_goal = left;
    if (left < 1e-6 && std::fabs(wrap_angle(want - pose.theta)) < 1e-6)
      status.state = msgs::NavState::arrived;
    else
      status.state = left < 0.3 ? msgs::NavState::final_approach : msgs::NavState::driving;
  }
};

struct Record {
  double t = 0.0;
  HospitalState state = HospitalState::localizing;
  HospitalOutput out;
  Pose2 pose;
  msgs::NavState nav = msgs::NavState::idle;
  int order_index = 0;  // the mission's position in the order after the step
};

struct HospitalLoop {
  HospitalMission mission;
  FakeNav nav;
  Pose2 pose{0.5, 0.5, 0.3};
  bool converged = true;
  bool pose_valid = true;
  // The laser's front check; by default true when the true pose is in the current cabinet's
  // square and within 0.05 rad of facing it (a good laser).
  std::function<bool(const Pose2&)> front_check;
  map::Map map = small_hospital();
  std::vector<int> order;
  double t = 0.0;
  double dt = 0.1;
  std::vector<Record> log;

  HospitalLoop(HospitalMission m, std::vector<int> visit_order)
      : mission(std::move(m)), order(std::move(visit_order)) {}

  bool good_front_check(const Pose2& p) const {
    const int i = mission.order_index();
    if (i >= static_cast<int>(order.size())) return false;
    const map::Cabinet& cab = map.cabinets[order[i]];
    return map::in_visit_square(cab, position(p)) && std::fabs(wrap_angle(p.theta - cab.target.theta)) < 0.05;
  }

  const HospitalOutput& step() {
    HospitalInput in;
    in.now_ns = static_cast<int64_t>(std::llround(t * 1e9));
    in.pose_valid = pose_valid;
    in.pose.x = pose.x;
    in.pose.y = pose.y;
    in.pose.theta = pose.theta;
    in.pose.converged = converged;
    in.nav = nav.status;
    in.front_check = front_check ? front_check(pose) : good_front_check(pose);
    const HospitalOutput& out = mission.step(in);
    log.push_back({t, mission.state(), out, pose, nav.status.state, mission.order_index()});
    // The world: a direct command moves the robot (rotation only here); else navigation does.
    if (out.has_command) {
      pose.theta = wrap_angle(pose.theta + out.command.w * dt);
      nav.status.goal_id = out.goal.id;
      nav.status.state = out.goal.active ? nav.status.state : msgs::NavState::idle;
    } else {
      nav.step(out.goal, pose, dt);
    }
    t += dt;
    return out;
  }
  void run_until(double t_end) {
    while (t < t_end - 1e-9 && mission.state() != HospitalState::done) step();
  }
  std::vector<std::string> texts() const {
    std::vector<std::string> v;
    for (const Record& r : log)
      for (const auto& e : r.out.events) v.push_back(e.text);
    return v;
  }
};

inline bool contains(const std::vector<std::string>& texts, const std::string& part) {
  for (const std::string& s : texts)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace pp::mission::test
