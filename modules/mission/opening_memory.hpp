// The escape mission's memory of the openings it has seen (odometry frame): each is a candidate
// until the robot has looked through it; one whose far side is a wall within exit_depth is a dead
// end (an alcove) and stays one, so the robot never goes back to it. Fixed capacity, no allocation.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "mission/gap_detector.hpp"

namespace pp::mission {

enum class OpeningState : uint8_t { candidate, dead_end, exit };

const char* to_string(OpeningState s) noexcept;

struct Opening {
  Vec2 a;  // entrance edge left of `direction`
  Vec2 b;  // entrance edge right of it
  Vec2 mid;
  Vec2 direction;  // unit, into the opening
  double width = 0.0;
  double reach = 0.0;  // m: deepest view behind the entrance line so far
  int sightings = 0;
  int failures = 0;  // approaches that did not get there
  OpeningState state = OpeningState::candidate;
};

struct OpeningParams {
  double exit_depth = 1.0;  // m behind the entrance line: beyond this it is no alcove
  int confirm_detections = 2;
};

class OpeningMemory {
 public:
  static constexpr int kCapacity = 16;

  explicit OpeningMemory(const OpeningParams& params = {}) : p_(params) {}

  // A gap seen from `odom` (robot frame gap): merged into the opening it matches, else remembered
  // as a new candidate (the oldest candidate makes room when full). Returns its index.
  int observe(const Gap& g, const Pose2& odom) noexcept;
  // Seen deep enough, often enough: worth driving to without looking any further.
  bool confirmed_deep(int i) const noexcept;
  // The best opening to go to from `from`: a confirmed deep one first, then the nearest candidate
  // judged least often unreachable; -1 when every opening is a dead end (or none is known).
  int next(Vec2 from) const noexcept;
  void judge(int i, OpeningState state) noexcept { items_[i].state = state; }
  void failed(int i) noexcept { ++items_[i].failures; }

  int count() const noexcept { return count_; }
  const Opening& operator[](int i) const noexcept { return items_[i]; }
  const OpeningParams& params() const noexcept { return p_; }

 private:
  OpeningParams p_;
  Opening items_[kCapacity];
  int count_ = 0;
};

}  // namespace pp::mission
