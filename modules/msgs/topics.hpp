// Topic names of the bus. Data flows one way: base -> sensing -> localization/obstacles ->
// planning -> control -> safety -> base. Only the safety monitor publishes kBaseCommand.
#pragma once

namespace pp::topics {

constexpr const char* kBaseScan = "base/scan";            // LaserScan, raw from the base
constexpr const char* kBaseOdom = "base/odom";            // Odometry, raw from the base
constexpr const char* kBaseCommand = "base/cmd";          // BaseCommand, safety -> base
constexpr const char* kGroundTruth = "sim/truth";         // GroundTruth, simulator only
constexpr const char* kSensingScan = "sensing/scan";      // LaserScan, validated
constexpr const char* kSensingOdom = "sensing/odom";      // Odometry, validated
constexpr const char* kPose = "localization/pose";        // PoseEstimate
constexpr const char* kObstacles = "world/obstacles";     // Obstacles
constexpr const char* kGoal = "mission/goal";             // NavGoal
constexpr const char* kPath = "planning/path";            // Path
constexpr const char* kCommandRequest = "control/cmd";    // BaseCommand, controller -> safety
constexpr const char* kSafetyStatus = "safety/status";    // SafetyStatus
constexpr const char* kMissionEvent = "mission/event";    // MissionEvent (queued)
constexpr const char* kHealth = "health/thread";          // ThreadHealth (queued)

}  // namespace pp::topics
