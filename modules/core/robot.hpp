// The PICO robot's fixed physical facts (pico-facts.md). Tunable limits live in the configuration;
// these are the hardware and the rules, which no configuration may exceed.
#pragma once

namespace pp::robot {

// Footprint rectangle around the base centre (robot frame).
constexpr double kFootprintXMin = -0.10;
constexpr double kFootprintXMax = 0.10;
constexpr double kFootprintYMin = -0.20;
constexpr double kFootprintYMax = 0.20;
constexpr double kHalfDiagonal = 0.2236;  // m

constexpr double kMaxSpeed = 0.5;             // m/s, magnitude of (vx, vy)
constexpr double kMaxTurnRate = 1.2;          // rad/s
constexpr double kMaxSpeedNearDynamic = 0.3;  // m/s while a dynamic object is within kDynamicRadius
constexpr double kDynamicRadius = 0.8;        // m
constexpr double kMinClearance = 0.05;        // m: the 5 cm stop

// Laser range finder.
constexpr int kLaserBeams = 1000;
constexpr double kLaserAngleMin = -2.0;
constexpr double kLaserAngleMax = 2.0;
constexpr double kLaserAngleIncrement = 4.0 / 999.0;
constexpr double kLaserRangeMin = 0.01;
constexpr double kLaserRangeMax = 10.0;
constexpr double kLaserRateHz = 30.0;
constexpr double kOdometryRateHz = 30.0;

}  // namespace pp::robot
