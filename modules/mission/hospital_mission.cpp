// The hospital state machine (see hospital_mission.hpp for the states and the contract).
#include "mission/hospital_mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace pp::mission {

using msgs::MissionEventKind;
using msgs::NavState;

const char* to_string(HospitalState s) noexcept {
  switch (s) {
    case HospitalState::localizing:
      return "localizing";
    case HospitalState::navigating:
      return "navigating";
    case HospitalState::waiting_for_route:
      return "waiting_for_route";
    case HospitalState::aligning:
      return "aligning";
    case HospitalState::nudging:
      return "nudging";
    case HospitalState::announcing:
      return "announcing";
    case HospitalState::relocalizing:
      return "relocalizing";
    case HospitalState::done:
      return "done";
  }
  return "?";
}

namespace {

const char* safety_name(msgs::SafetyState s) noexcept {
  switch (s) {
    case msgs::SafetyState::ok:
      return "ok";
    case msgs::SafetyState::limiting:
      return "limiting";
    case msgs::SafetyState::stopping:
      return "stopping";
    case msgs::SafetyState::stopped:
      return "stopped";
  }
  return "?";
}

}  // namespace

Result<HospitalMission> HospitalMission::create(const map::Map& map, const std::vector<int>& order,
                                                const HospitalConfig& config) {
  const std::string where = "hospital mission (map " + map.source + ")";
  if (order.empty()) return Error{where + ": the cabinet order is empty"};
  if (map.cabinets.empty()) return Error{where + ": the map has no cabinets"};
  std::vector<map::Cabinet> cabinets;
  cabinets.reserve(order.size());
  const int n = static_cast<int>(map.cabinets.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int c = order[i];
    if (c < 0 || c >= n)
      return Error{where + ": order[" + std::to_string(i) + "] = cabinet " + std::to_string(c) +
                   " does not exist (cabinets are 0-" + std::to_string(n - 1) + ")"};
    const map::Cabinet& cab = map.cabinets[c];
    if (!map::in_visit_square(cab, position(cab.target)))
      return Error{where + ": cabinets[" + std::to_string(c) + "].target is outside the cabinet's visit square"};
    const double facing = std::atan2(-cab.outward.y, -cab.outward.x);
    if (std::fabs(wrap_angle(cab.target.theta - facing)) > 0.01)
      return Error{where + ": cabinets[" + std::to_string(c) + "].target does not face the cabinet"};
    cabinets.push_back(cab);
  }
  return HospitalMission(std::move(cabinets), order, config);
}

HospitalMission::HospitalMission(std::vector<map::Cabinet> cabinets, std::vector<int> order,
                                 const HospitalConfig& config)
    : cabinets_(std::move(cabinets)), order_(std::move(order)), cfg_(config) {}

void HospitalMission::emit(MissionEventKind kind, int cabinet, const char* fmt, ...) noexcept {
  va_list args;
  va_start(args, fmt);
  out_.events.add_v(kind, cabinet, now_ns_, ++event_seq_, fmt, args);
  va_end(args);
}

// "[hospital] cabinet N (i/k): ..." while a cabinet is current, "[hospital] ..." otherwise.
void HospitalMission::emit_state(const char* fmt, ...) noexcept {
  char body[sizeof(msgs::MissionEvent::text)];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(body, sizeof(body), fmt, args);
  va_end(args);
  const int k = static_cast<int>(order_.size());
  if (index_ < k && state_ != HospitalState::localizing)
    emit(MissionEventKind::state, order_[index_], "[hospital] cabinet %d (%d/%d): %s", order_[index_], index_ + 1, k,
         body);
  else
    emit(MissionEventKind::state, -1, "[hospital] %s", body);
}

void HospitalMission::enter(HospitalState s) noexcept {
  state_ = s;
  state_since_ = now_;
}

void HospitalMission::command(double w) noexcept {
  out_.has_command = true;
  out_.command = msgs::BaseCommand{};
  out_.command.header.stamp_ns = now_ns_;
  out_.command.w = w;
  out_.command.source = msgs::CommandSource::mission;
}

void HospitalMission::new_target_goal() noexcept {
  const map::Cabinet& cab = cabinets_[index_];
  goal_ = msgs::NavGoal{};
  goal_.id = next_goal_id_++;
  goal_.active = true;
  goal_.x = cab.target.x;
  goal_.y = cab.target.y;
  goal_.theta = cab.target.theta;
  goal_.tolerance_xy = std::min(cfg_.goal_tolerance_xy, 0.25 * cab.front_length);
  goal_.tolerance_theta = cfg_.goal_tolerance_theta;
  goal_since_ = now_;
  nav_seen_ = false;
  nav_state_ = NavState::idle;
  blocked_since_ = -1.0;
}

void HospitalMission::new_hold_goal() noexcept {
  goal_ = msgs::NavGoal{};
  goal_.id = next_goal_id_++;
  goal_.active = false;
  nav_seen_ = false;
  nav_state_ = NavState::idle;
}

void HospitalMission::start_cabinet(const char* why) noexcept {
  route_attempts_ = 0;
  repositions_ = 0;
  turning_ = false;
  nudges_done_ = 0;
  nudges_exhausted_ = false;
  new_target_goal();
  enter(HospitalState::navigating);
  emit_state("navigating to (%.2f, %.2f, %.2f)%s", goal_.x, goal_.y, goal_.theta, why);
}

bool HospitalMission::in_square_and_facing(const msgs::PoseEstimate& pose, double* heading_error) const noexcept {
  const map::Cabinet& cab = cabinets_[index_];
  const double err = wrap_angle(pose.theta - cab.target.theta);
  if (heading_error) *heading_error = err;
  return map::in_visit_square(cab, Vec2{pose.x, pose.y}) && std::fabs(err) <= cfg_.facing_tolerance;
}

bool HospitalMission::check_lost() noexcept {
  if (unconverged_since_ < 0.0 || now_ - unconverged_since_ < cfg_.lost_debounce_s) return false;
  emit_state("localization lost (not converged for %.1f s): stopping to relocalize", now_ - unconverged_since_);
  new_hold_goal();
  enter(HospitalState::relocalizing);
  command(0.0);
  return true;
}

const HospitalOutput& HospitalMission::step(const HospitalInput& in) noexcept {
  now_ns_ = in.now_ns;
  now_ = static_cast<double>(in.now_ns) * 1e-9;
  out_.events.clear();
  out_.has_command = false;
  out_.command = msgs::BaseCommand{};

  if (!started_) {
    started_ = true;
    start_time_ = now_;
    still_since_ = now_;
    last_localize_report_ = now_;
    enter(HospitalState::localizing);
    new_hold_goal();
    char list[64] = {};
    int len = 0;
    for (std::size_t i = 0; i < order_.size() && len < static_cast<int>(sizeof(list)) - 8; ++i)
      len += std::snprintf(list + len, sizeof(list) - len, i ? ", %d" : "%d", order_[i]);
    emit_state("localizing: waiting for the pose estimate to converge before any goal (order: %s)", list);
  }

  // Limiting (slowing near things) is routine; only a stop and the recovery from it are news.
  const auto stopped = [](msgs::SafetyState s) {
    return s == msgs::SafetyState::stopping || s == msgs::SafetyState::stopped;
  };
  if (stopped(in.safety) != stopped(safety_)) {
    emit_state("safety monitor: %s", safety_name(in.safety));
  }
  safety_ = in.safety;

  const bool converged = in.pose_valid && in.pose.converged;
  if (converged) {
    if (converged_since_ < 0.0) converged_since_ = now_;
    unconverged_since_ = -1.0;
  } else {
    converged_since_ = -1.0;
    if (unconverged_since_ < 0.0) unconverged_since_ = now_;
  }

  switch (state_) {
    case HospitalState::localizing:
      step_localizing(in);
      break;
    case HospitalState::navigating:
      step_navigating(in);
      break;
    case HospitalState::waiting_for_route:
      step_waiting_for_route(in);
      break;
    case HospitalState::aligning:
      step_aligning(in);
      break;
    case HospitalState::nudging:
      step_nudging(in);
      break;
    case HospitalState::announcing:
      step_announcing(in);
      break;
    case HospitalState::relocalizing:
      step_relocalizing(in);
      break;
    case HospitalState::done:
      break;
  }
  track_idle(in);

  out_.goal = goal_;
  out_.goal.header.stamp_ns = now_ns_;
  out_.goal.header.seq = goal_.id;
  out_.status = state_ == HospitalState::done ? MissionStatus::success : MissionStatus::running;
  return out_;
}

void HospitalMission::step_localizing(const HospitalInput& in) noexcept {
  const bool converged = converged_since_ >= 0.0;
  if (converged && now_ - converged_since_ >= cfg_.converge_hold_s) {
    emit_state("localized at (%.2f, %.2f, %.2f) after %.1f s", in.pose.x, in.pose.y, in.pose.theta, now_ - start_time_);
    start_cabinet("");
    return;
  }
  if (converged) {
    command(0.0);  // hold still while the estimate proves stable
  } else {
    const double phase = std::fmod(now_ - state_since_, 2.0 * cfg_.localize_sweep_s);
    command((phase < cfg_.localize_sweep_s ? 1.0 : -1.0) * cfg_.localize_turn_rate);
  }
  if (now_ - last_localize_report_ >= cfg_.localize_report_s) {
    last_localize_report_ = now_;
    emit_state("still localizing after %.0f s: turning in place to help the filter converge", now_ - state_since_);
  }
}

void HospitalMission::step_relocalizing(const HospitalInput& in) noexcept {
  const bool converged = converged_since_ >= 0.0;
  if (converged && now_ - converged_since_ >= cfg_.converge_hold_s) {
    new_target_goal();
    enter(HospitalState::navigating);
    emit_state("relocalized at (%.2f, %.2f, %.2f): resuming, navigating to (%.2f, %.2f, %.2f)", in.pose.x, in.pose.y,
               in.pose.theta, goal_.x, goal_.y, goal_.theta);
    return;
  }
  if (converged) {
    command(0.0);
  } else {
    const double phase = std::fmod(now_ - state_since_, 2.0 * cfg_.localize_sweep_s);
    command((phase < cfg_.localize_sweep_s ? 1.0 : -1.0) * cfg_.localize_turn_rate);
  }
}

void HospitalMission::step_navigating(const HospitalInput& in) noexcept {
  if (check_lost()) return;
  if (now_ - goal_since_ >= cfg_.nav_timeout_s) {
    const double waited = now_ - goal_since_;
    new_target_goal();
    emit_state("no arrival after %.0f s: replanning, navigating to (%.2f, %.2f, %.2f)", waited, goal_.x, goal_.y,
               goal_.theta);
    return;
  }
  if (in.nav.goal_id != goal_.id) return;  // navigation has not taken this goal up yet
  const NavState s = in.nav.state;
  const bool changed = !nav_seen_ || s != nav_state_;
  const NavState before = nav_state_;
  nav_seen_ = true;
  nav_state_ = s;
  if (s != NavState::blocked) blocked_since_ = -1.0;
  switch (s) {
    case NavState::arrived:
      enter(HospitalState::aligning);
      window_start_ = now_;
      front_ok_steps_ = 0;
      turning_ = false;
      emit_state("arrived: checking the visit square, the heading and the cabinet front");
      return;
    case NavState::no_route:
      ++route_attempts_;
      new_hold_goal();
      enter(HospitalState::waiting_for_route);
      emit_state("no route (attempt %d): the planner finds no path (door closed?); retrying in %.1f s", route_attempts_,
                 cfg_.route_retry_s);
      return;
    case NavState::blocked:
      if (changed) {
        blocked_since_ = now_;
        emit_state("blocked %.2f m from the goal: control is recovering (%u recoveries)", in.nav.distance_to_goal,
                   in.nav.recoveries);
      } else if (blocked_since_ >= 0.0 && now_ - blocked_since_ >= cfg_.blocked_replan_s) {
        const double held = now_ - blocked_since_;
        new_target_goal();
        emit_state("blocked for %.0f s: replanning, navigating to (%.2f, %.2f, %.2f)", held, goal_.x, goal_.y,
                   goal_.theta);
      }
      return;
    case NavState::recovering:
      if (changed) emit_state("recovering (%u so far)", in.nav.recoveries);
      return;
    case NavState::final_approach:
      if (changed) emit_state("final approach (%.2f m to go)", in.nav.distance_to_goal);
      return;
    case NavState::driving:
      if (changed && (before == NavState::blocked || before == NavState::recovering))
        emit_state("moving again (%.2f m to go)", in.nav.distance_to_goal);
      return;
    case NavState::idle:
      return;
  }
}

void HospitalMission::step_waiting_for_route(const HospitalInput& /*in*/) noexcept {
  if (check_lost()) return;
  if (now_ - state_since_ < cfg_.route_retry_s) return;
  new_target_goal();
  enter(HospitalState::navigating);
  emit_state("replanning (attempt %d), navigating to (%.2f, %.2f, %.2f)", route_attempts_ + 1, goal_.x, goal_.y,
             goal_.theta);
}

void HospitalMission::announce() noexcept {
  ++visited_;
  const int c = order_[index_];
  enter(HospitalState::announcing);
  emit(MissionEventKind::announcement, c, "I arrived at cabinet %d", c);
}

void HospitalMission::step_aligning(const HospitalInput& in) noexcept {
  if (check_lost()) return;
  if (idle_move_until_ > now_) {  // never confirm while an idle move turns the robot
    front_ok_steps_ = 0;
    window_start_ = now_;
    return;
  }
  double herr = 0.0;
  if (!in_square_and_facing(in.pose, &herr)) {
    front_ok_steps_ = 0;
    window_start_ = now_;
    const bool in_square = map::in_visit_square(cabinets_[index_], Vec2{in.pose.x, in.pose.y});
    // In the square but navigation keeps arriving off the heading: hold navigation and turn in
    // place (bounded).
    if (in_square && repositions_ >= cfg_.turn_after_repositions) {
      if (!turning_) {
        turning_ = true;
        turn_since_ = now_;
        new_hold_goal();
        emit_state("in the square but %.2f rad off the heading: turning in place to face the cabinet", herr);
      }
      if (now_ - turn_since_ < cfg_.turn_timeout_s) {
        command(std::clamp(-cfg_.turn_gain * herr, -cfg_.turn_rate, cfg_.turn_rate));
        return;
      }
    } else if (now_ - state_since_ < cfg_.settle_s) {
      return;
    }
    turning_ = false;
    ++repositions_;
    new_target_goal();
    enter(HospitalState::navigating);
    emit_state("%s by the pose estimate (heading error %.2f rad): repositioning (attempt %d)",
               in_square ? "not facing the cabinet" : "not in the visit square", herr, repositions_);
    return;
  }
  // Once turning, finish the turn to the goal's tolerance, not just to "facing".
  if (turning_) {
    if (std::fabs(herr) > cfg_.goal_tolerance_theta && now_ - turn_since_ < cfg_.turn_timeout_s) {
      command(std::clamp(-cfg_.turn_gain * herr, -cfg_.turn_rate, cfg_.turn_rate));
      front_ok_steps_ = 0;
      window_start_ = now_;
      return;
    }
    turning_ = false;
    command(0.0);
  }
  if (in.front_check) {
    if (++front_ok_steps_ >= cfg_.front_confirm_steps) {
      announce();
      return;
    }
  } else {
    front_ok_steps_ = 0;
  }
  if (now_ - window_start_ < cfg_.front_window_s) return;
  if (nudges_exhausted_ || cfg_.max_nudges <= 0) {
    emit_state(
        "front check failed after %d nudges; the pose estimate says in the square and facing "
        "(%.2f rad): announcing",
        nudges_done_, herr);
    announce();
    return;
  }
  nudges_done_ = 0;
  front_ok_steps_ = 0;
  nudge_start_ = now_;
  new_hold_goal();
  enter(HospitalState::nudging);
  emit_state("front check failed for %.1f s: nudging (1/%d)", cfg_.front_window_s, cfg_.max_nudges);
  step_nudging(in);  // the first nudge starts turning in this very step
}

void HospitalMission::step_nudging(const HospitalInput& in) noexcept {
  if (check_lost()) return;
  const int n = cfg_.max_nudges;
  // Pattern +1, -2, +2, ..., -/+1 units: it ends where it began. Each nudge turns from the step
  // it starts in until the first step at or after its turn time, so the turns cancel exactly at a
  // steady step rate.
  auto turn_time = [&](int k) { return ((k == 0 || k == n - 1) ? 1.0 : 2.0) * cfg_.nudge_s; };
  double t = now_ - nudge_start_;
  if (t >= turn_time(nudges_done_) + cfg_.nudge_pause_s) {
    ++nudges_done_;
    front_ok_steps_ = 0;
    if (nudges_done_ >= n) {
      nudges_exhausted_ = true;
      new_target_goal();
      enter(HospitalState::navigating);
      emit_state("front check still failing after %d nudges: back to the target pose (%.2f, %.2f, %.2f)", n, goal_.x,
                 goal_.y, goal_.theta);
      return;
    }
    nudge_start_ = now_;
    t = 0.0;
    emit_state("front check failed: nudging (%d/%d)", nudges_done_ + 1, n);
  }
  if (t < turn_time(nudges_done_)) {
    command((nudges_done_ % 2 == 0 ? 1.0 : -1.0) * cfg_.nudge_turn_rate);
    return;
  }
  command(0.0);
  if (in.front_check && in_square_and_facing(in.pose, nullptr)) {
    if (++front_ok_steps_ >= cfg_.front_confirm_steps) announce();
  } else {
    front_ok_steps_ = 0;
  }
}

void HospitalMission::step_announcing(const HospitalInput& in) noexcept {
  (void)in;
  if (now_ - state_since_ < cfg_.announce_hold_s) return;
  ++index_;
  if (index_ >= static_cast<int>(order_.size())) {
    new_hold_goal();
    enter(HospitalState::done);
    emit(MissionEventKind::success, -1, "[hospital] done: all %d cabinets visited in %.1f s",
         static_cast<int>(order_.size()), now_ - start_time_);
    return;
  }
  start_cabinet("");
}

void HospitalMission::track_idle(const HospitalInput& in) noexcept {
  if (state_ == HospitalState::done) return;
  if (in.pose_valid) {
    const Pose2 p{in.pose.x, in.pose.y, in.pose.theta};
    if (!idle_ref_valid_ || norm(position(p) - position(idle_ref_)) > cfg_.still_distance ||
        std::fabs(wrap_angle(p.theta - idle_ref_.theta)) > cfg_.still_angle) {
      idle_ref_valid_ = true;
      idle_ref_ = p;
      still_since_ = now_;
    }
  }
  if (idle_move_until_ > now_) {
    if (!out_.has_command) command(idle_dir_ * cfg_.idle_turn_rate);
    return;
  }
  if (now_ - still_since_ < cfg_.idle_limit_s) return;
  idle_dir_ = -idle_dir_;
  idle_move_until_ = now_ + cfg_.idle_move_s;
  emit_state("standing still for %.0f s: small safe move (turning in place)", now_ - still_since_);
  still_since_ = now_;
  if (!out_.has_command) command(idle_dir_ * cfg_.idle_turn_rate);
}

}  // namespace pp::mission
