// The typed topics of the bus. A Topic<T> ties a name to its message type, so a publisher and a
// subscriber cannot disagree on what travels. Data flows one way: base -> sensing ->
// localization/obstacles -> planning -> control -> safety -> base. Only the safety monitor
// publishes kBaseCommand.
#pragma once

#include "msgs/base_command.hpp"
#include "msgs/ground_truth.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/mission_event.hpp"
#include "msgs/nav_goal.hpp"
#include "msgs/nav_status.hpp"
#include "msgs/obstacles.hpp"
#include "msgs/odometry.hpp"
#include "msgs/open_door_request.hpp"
#include "msgs/path.hpp"
#include "msgs/pose_estimate.hpp"
#include "msgs/safety_status.hpp"
#include "msgs/thread_health.hpp"

namespace pp::msgs {

template <typename T>
struct Topic {
  using Message = T;
  const char* name;
};

}  // namespace pp::msgs

namespace pp::topics {

using namespace pp::msgs;
constexpr Topic<LaserScan> kBaseScan{"base/scan"};        // raw from the base
constexpr Topic<Odometry> kBaseOdom{"base/odom"};         // raw from the base
constexpr Topic<BaseCommand> kBaseCommand{"base/cmd"};    // safety -> base, the only writer
constexpr Topic<GroundTruth> kGroundTruth{"sim/truth"};   // simulator -> referee, pictures
constexpr Topic<LaserScan> kSensingScan{"sensing/scan"};  // validated scan
constexpr Topic<Odometry> kSensingOdom{"sensing/odom"};   // validated odometry
constexpr Topic<PoseEstimate> kPose{"localization/pose"};
constexpr Topic<Obstacles> kObstacles{"world/obstacles"};
constexpr Topic<NavGoal> kGoal{"mission/goal"};
constexpr Topic<Path> kPath{"planning/path"};
constexpr Topic<NavStatus> kNavStatus{"control/status"};
constexpr Topic<BaseCommand> kCommandRequest{"control/cmd"};  // controller -> safety
constexpr Topic<BaseCommand> kMissionCommand{"mission/cmd"};  // mission -> control (turns in place)
constexpr Topic<SafetyStatus> kSafetyStatus{"safety/status"};
constexpr Topic<MissionEvent> kMissionEvent{"mission/event"};        // queued
constexpr Topic<ThreadHealth> kHealth{"health/thread"};              // queued
constexpr Topic<OpenDoorRequest> kOpenDoorRequest{"sim/open_door"};  // queued, program -> simulator
constexpr Topic<MissionEvent> kSimRun{"sim/run"};  // queued, `picopilot sim` -> program: run started/ended

}  // namespace pp::topics
