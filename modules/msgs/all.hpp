// Every bus message type, for code that binds them all (bus tests, the health table).
#pragma once

#include "msgs/base_command.hpp"
#include "msgs/ground_truth.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/mission_event.hpp"
#include "msgs/nav_goal.hpp"
#include "msgs/obstacles.hpp"
#include "msgs/odometry.hpp"
#include "msgs/path.hpp"
#include "msgs/pose_estimate.hpp"
#include "msgs/safety_status.hpp"
#include "msgs/thread_health.hpp"
#include "msgs/topics.hpp"
