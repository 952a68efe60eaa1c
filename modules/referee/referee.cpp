// Referee bookkeeping: contact edges, clearance and speed extremes, idle intervals, the escape line,
// announcement judging and localization error statistics.
#include "referee/referee.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/robot.hpp"

namespace pp::referee {
namespace {

double seconds(int64_t t_ns) noexcept { return static_cast<double>(t_ns) * 1e-9; }

const char* mission_label(scenario::Mission m) noexcept {
  switch (m) {
    case scenario::Mission::hospital:
      return "hospital";
    case scenario::Mission::escape:
      return "escape";
    case scenario::Mission::drive:
      return "drive";
  }
  return "unknown";
}

std::string fmt(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

bool in_square(const map::Cabinet& cab, Vec2 p) noexcept {
  if (cab.shape.sides.empty() || !(cab.front_length > 0.0)) return false;
  const Segment& front = cab.shape.sides[0];
  const Vec2 along = (1.0 / cab.front_length) * (front.b - front.a);
  const Vec2 rel = p - front.a;
  const double s = dot(rel, along);
  const double d = dot(rel, cab.outward);
  return s >= 0.0 && s <= cab.front_length && d >= 0.0 && d <= cab.front_length;
}

bool arrival_words(const std::string& text) noexcept {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"arrived", "reached", "at cabinet"})
    if (lower.find(word) != std::string::npos) return true;
  return false;
}

double facing_error(const map::Cabinet& cab, const Pose2& truth) noexcept {
  return wrap_angle(truth.theta - std::atan2(-cab.outward.y, -cab.outward.x));
}

Referee::Referee(const map::Map& map, const scenario::Scenario& scenario)
    : mission_(scenario.mission),
      requested_(scenario.cabinets),
      cabinets_(map.cabinets),
      has_finish_(scenario.finish_line.has_value()),
      time_limit_s_(scenario.time_limit_s),
      started_(std::chrono::steady_clock::now()) {
  if (has_finish_) finish_ = *scenario.finish_line;
  visits_.reserve(requested_.size() + 8);
  contacts_.reserve(kMaxContacts);
}

bool Referee::escaped(const Pose2& truth) const noexcept {
  const Vec2 d = finish_.b - finish_.a;
  using namespace robot;
  const Vec2 corners[4] = {{kFootprintXMin, kFootprintYMin},
                           {kFootprintXMax, kFootprintYMin},
                           {kFootprintXMax, kFootprintYMax},
                           {kFootprintXMin, kFootprintYMax}};
  for (const Vec2& c : corners)
    if (cross(d, transform(truth, c) - finish_.a) * start_side_ >= 0.0) return false;
  return true;
}

void Referee::observe(int64_t t_ns, const Pose2& truth, double vx, double vy, double w, double clearance_m,
                      bool collision, const ContactInfo& info) noexcept {
  const double t = seconds(t_ns);
  if (!observed_) {
    observed_ = true;
    if (has_finish_) {
      const double side = cross(finish_.b - finish_.a, position(truth) - finish_.a);
      start_side_ = side < 0.0 ? -1.0 : 1.0;
    }
  }
  sim_time_s_ = t;

  const bool contact = collision || clearance_m <= 0.0;
  const double speed = std::hypot(vx, vy);
  if (contact && !in_contact_) {
    ++collisions_;
    if (std::isnan(first_collision_t_)) first_collision_t_ = t;
    const double driving = std::isnan(info.robot_speed_mps) ? speed : info.robot_speed_mps;
    const bool robot = info.robot_moving_towards && driving >= kIdleSpeed;
    if (robot) ++collisions_robot_;
    if (contacts_.size() < kMaxContacts) {  // capacity reserved: no allocation here
      contacts_.emplace_back();
      Contact& c = contacts_.back();
      c.t = t;
      c.object = info.object;
      c.robot_speed_mps = driving;
      c.kind = robot ? "robot" : "struck";
      c.pose = truth;
    }
  }
  in_contact_ = contact;
  if (clearance_m < min_clearance_) {
    min_clearance_ = clearance_m;
    min_clearance_t_ = t_ns * 1e-9;
    min_clearance_pose_ = truth;
  }

  max_speed_ = std::max(max_speed_, speed);
  max_turn_ = std::max(max_turn_, std::abs(w));

  if (!mission_done()) {
    const bool idle = speed < kIdleSpeed && std::abs(w) < kIdleTurnRate;
    if (idle) {
      if (!idle_) idle_since_ = t;
      longest_idle_ = std::max(longest_idle_, t - idle_since_);
    }
    idle_ = idle;
  }

  if (mission_ == scenario::Mission::escape && has_finish_ && !mission_done() && escaped(truth)) mission_done_t_ = t;
}

void Referee::announce(int64_t t_ns, int cabinet, const Pose2& truth, const std::string& text) {
  const bool arrival = arrival_words(text);
  const auto square_of = [&](int c) {
    return c >= 0 && c < static_cast<int>(cabinets_.size()) &&
           in_square(cabinets_[static_cast<size_t>(c)], position(truth));
  };
  if (cabinet < 0 && arrival) {  // "Reached cabinet": the one it stands at, if any
    for (int c = 0; c < static_cast<int>(cabinets_.size()) && cabinet < 0; ++c)
      if (square_of(c)) cabinet = c;
  }
  const bool claim = arrival || (cabinet >= 0 && square_of(cabinet));
  if (!claim) {
    talk_.push_back({seconds(t_ns), text});
    return;
  }
  Visit v;
  v.cabinet = cabinet;
  v.t = seconds(t_ns);
  v.text = text;
  if (cabinet >= 0 && cabinet < static_cast<int>(cabinets_.size())) {
    const map::Cabinet& cab = cabinets_[static_cast<size_t>(cabinet)];
    v.in_square = in_square(cab, position(truth));
    v.heading_err_rad = facing_error(cab, truth);
    v.facing = std::abs(v.heading_err_rad) <= kFacingToleranceRad;
  }
  const bool expected = mission_ == scenario::Mission::hospital && !mission_done() &&
                        next_cabinet_ < requested_.size() && requested_[next_cabinet_] == cabinet;
  v.accepted = expected && v.in_square && v.facing;
  if (v.accepted) {
    ++next_cabinet_;
    if (next_cabinet_ == requested_.size()) mission_done_t_ = v.t;
  }
  visits_.push_back(std::move(v));
}

void Referee::estimate(int64_t t_ns, const Pose2& truth, const Pose2& est, bool converged) noexcept {
  if (!loc_.converged) {
    if (!converged) return;
    loc_.converged = true;
    loc_.convergence_time_s = seconds(t_ns);
  }
  const double e2 = (est.x - truth.x) * (est.x - truth.x) + (est.y - truth.y) * (est.y - truth.y);
  const double eh = wrap_angle(est.theta - truth.theta);
  ++loc_.samples;
  loc_sum_sq_ += e2;
  loc_sum_sq_heading_ += eh * eh;
  const double e = std::sqrt(e2);
  if (!(e <= loc_.max_err_m)) loc_.max_err_m = e;  // also replaces the initial NaN
  // Lost: not converged, or converged but wrong. The longest such stretch is the recovery time.
  const double t = seconds(t_ns);
  const bool lost = !converged || e > kLostError;
  if (lost && !lost_) lost_since_ = t;
  if (lost) loc_.longest_lost_s = std::max(loc_.longest_lost_s, t - lost_since_);
  lost_ = lost;
}

Report Referee::report() const {
  Report r;
  r.mission = mission_label(mission_);
  r.cabinets_requested = requested_;
  for (const Visit& v : visits_)
    if (v.in_square && v.facing) r.cabinets_visited.push_back(v.cabinet);
  r.visits = visits_;
  r.talk = talk_;
  r.sim_time_s = sim_time_s_;
  r.wall_time_s = wall_time_s_ >= 0.0
                      ? wall_time_s_
                      : std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  r.collisions = collisions_;
  r.collisions_robot = collisions_robot_;
  r.collisions_struck = collisions_ - collisions_robot_;
  r.contacts = contacts_;
  r.min_clearance_m = std::isfinite(min_clearance_) ? min_clearance_ : NAN;
  r.min_clearance_t = std::isfinite(min_clearance_) ? min_clearance_t_ : NAN;
  r.min_clearance_pose = min_clearance_pose_;
  r.max_speed_mps = max_speed_;
  r.max_turn_rps = max_turn_;
  r.longest_idle_s = longest_idle_;
  r.localization = loc_;
  if (loc_.samples > 0) {
    r.localization.rmse_m = std::sqrt(loc_sum_sq_ / static_cast<double>(loc_.samples));
    r.localization.rmse_heading_rad = std::sqrt(loc_sum_sq_heading_ / static_cast<double>(loc_.samples));
  }
  r.first_collision_t = first_collision_t_;
  r.mission_done_t = mission_done_t_;
  r.time_limit_s = time_limit_s_;

  // The verdict.
  auto& f = r.failures;
  if (!observed_) f.push_back("no observations");
  if (collisions_ > 0)
    f.push_back(std::to_string(collisions_) + " collision(s), first at " + fmt(first_collision_t_) + " s");
  if (mission_ != scenario::Mission::drive && longest_idle_ > kMaxIdleS)
    f.push_back("no sensible movement for " + fmt(longest_idle_) + " s (> " + fmt(kMaxIdleS, 0) + " s)");
  if (mission_ == scenario::Mission::escape) {
    if (!has_finish_)
      f.push_back("escape scenario without finish_line");
    else if (!mission_done())
      f.push_back("the footprint never got entirely past the finish line");
    else if (mission_done_t_ > time_limit_s_)
      f.push_back("escaped at " + fmt(mission_done_t_) + " s, after the time limit " + fmt(time_limit_s_, 1) + " s");
  }
  if (mission_ == scenario::Mission::hospital) {
    for (size_t i = 0; i < visits_.size(); ++i) {
      const Visit& v = visits_[i];
      if (v.accepted) continue;
      std::string why =
          "claim " + std::to_string(i) + " (cabinet " + std::to_string(v.cabinet) + " at " + fmt(v.t) + " s):";
      if (v.cabinet < 0 || v.cabinet >= static_cast<int>(cabinets_.size()))
        why += " no such cabinet";
      else {
        if (!v.in_square) why += " not in the square";
        if (!v.facing) why += " not facing it (" + fmt(v.heading_err_rad * 180.0 / kPi, 1) + " deg)";
      }
      // Which cabinet was due when this announcement was made: count the accepted ones before it.
      size_t due = 0;
      for (size_t k = 0; k < i; ++k) due += visits_[k].accepted ? 1 : 0;
      if (due >= requested_.size())
        why += " after every requested cabinet was visited";
      else if (requested_[due] != v.cabinet)
        why += " out of order (cabinet " + std::to_string(requested_[due]) + " was due)";
      f.push_back(why);
    }
    if (next_cabinet_ < requested_.size())
      f.push_back("visited " + std::to_string(next_cabinet_) + " of " + std::to_string(requested_.size()) +
                  " requested cabinets");
    else if (mission_done_t_ > time_limit_s_)
      f.push_back("done at " + fmt(mission_done_t_) + " s, after the time limit " + fmt(time_limit_s_, 1) + " s");
    if (requested_.empty()) f.push_back("hospital scenario without cabinets");
  }
  r.success = f.empty();
  return r;
}

}  // namespace pp::referee
