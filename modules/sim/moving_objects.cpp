// Actor, person and door motion. Actors are integrated (their motion depends on the robot through
// the trigger and the pause); people and doors are closed-form functions of time, so they are exact
// and cannot drift with the step size.
#include "sim/moving_objects.hpp"

#include <algorithm>
#include <cmath>

namespace pp::sim {

ActorModel::ActorModel(const scenario::Actor& actor, double pause_margin) noexcept
    : actor_(actor),
      pause_radius_(pause_margin < 0.0 ? -1.0 : 0.5 * std::hypot(actor.length, actor.width) + pause_margin) {
  const Vec2 d = position(actor.final_pose) - position(actor.init_pose);
  path_length_ = norm(d);
  dir_ = path_length_ > 0.0 ? (1.0 / path_length_) * d : Vec2{1.0, 0.0};
}

Rect ActorModel::rect() const noexcept {
  const Vec2 c = position(actor_.init_pose) + s_ * dir_;
  return Rect{{c.x, c.y, actor_.init_pose.theta}, actor_.length, actor_.width};
}

void ActorModel::step(Vec2 robot_centre, int64_t t_ns, double dt) noexcept {
  const Rect r = rect();
  const double dist = norm(robot_centre - position(r.pose));
  if (!triggered_) {
    // It starts moving from the next substep on, so that its position is v * (t - trigger time).
    if (dist < actor_.trigger_radius) {
      triggered_ = true;
      trigger_ns_ = t_ns;
    }
    return;
  }
  if (finished_ || path_length_ <= 0.0 || actor_.velocity <= 0.0) return;
  paused_ = pause_radius_ >= 0.0 && dist < pause_radius_;
  if (paused_) return;
  double remaining = actor_.velocity * dt;
  while (remaining > 0.0) {
    const double to_end = sense_ > 0 ? path_length_ - s_ : s_;
    if (remaining < to_end) {
      s_ += sense_ * remaining;
      break;
    }
    s_ = sense_ > 0 ? path_length_ : 0.0;
    remaining -= to_end;
    if (!actor_.repeat) {
      finished_ = true;
      break;
    }
    sense_ = -sense_;
  }
}

PersonModel::PersonModel(const scenario::Person& person) : person_(person) {
  cumulative_.push_back(0.0);
  const auto& w = person_.waypoints;
  for (size_t i = 0; i < w.size(); ++i) cumulative_.push_back(cumulative_.back() + norm(w[(i + 1) % w.size()] - w[i]));
}

Disc PersonModel::disc_at(int64_t t_ns) const noexcept {
  const auto& w = person_.waypoints;
  if (w.empty()) return Disc{{}, person_.radius};
  const double loop = cumulative_.back();
  const double t = t_ns * 1e-9 - person_.start_s;
  if (t <= 0.0 || loop <= 0.0 || person_.velocity <= 0.0) return Disc{w[0], person_.radius};
  const double s = std::fmod(person_.velocity * t, loop);
  // The segment containing s: cumulative_ is increasing, the last entry is the loop length.
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - cumulative_.begin()) - 1));
  const size_t k = std::min(i, w.size() - 1);
  const Vec2 a = w[k], b = w[(k + 1) % w.size()];
  const double len = cumulative_[k + 1] - cumulative_[k];
  const double f = len > 0.0 ? (s - cumulative_[k]) / len : 0.0;
  return Disc{a + f * (b - a), person_.radius};
}

DoorSchedule::DoorSchedule(const std::vector<scenario::DoorEvent>& events) {
  for (const auto& e : events) {
    closed_at_start_ = closed_at_start_ || e.closed_at_start;
    if (e.closed_from_s) events_.emplace_back(to_ns(*e.closed_from_s), true);
    if (e.open_from_s) events_.emplace_back(to_ns(*e.open_from_s), false);
  }
  std::stable_sort(events_.begin(), events_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

bool DoorSchedule::closed_at(int64_t t_ns) const noexcept {
  bool closed = closed_at_start_;
  for (const auto& [t, c] : events_) {
    if (t > t_ns) break;
    closed = c;
  }
  return closed;
}

}  // namespace pp::sim
