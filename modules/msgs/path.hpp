// A planned path in the map frame, from the robot towards a goal.
#pragma once

#include "core/geometry.hpp"
#include "msgs/header.hpp"

namespace pp::msgs {

enum class PathStatus : uint8_t { none, valid, no_route, goal_unreachable };

struct Path {
  static constexpr uint32_t kMaxPoses = 512;
  Header header;
  uint64_t goal_id = 0;  // the NavGoal this path leads to
  PathStatus status = PathStatus::none;
  uint32_t count = 0;
  Pose2 poses[kMaxPoses] = {};
};

}  // namespace pp::msgs
