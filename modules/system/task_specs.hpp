// The timing contract of every task: period, deadline and SCHED_FIFO priority. The safety monitor
// has the highest priority; sensing next, then localization, control, planning and the mission.
#pragma once

#include <vector>

#include "rt/task.hpp"

namespace pp::system {

struct TaskSpecs {
  rt::TaskSpec safety{"safety", rt::from_millis(10), rt::from_millis(5), 90};
  rt::TaskSpec sim_base{"sim_base", rt::from_millis(10), rt::from_millis(10), 85};
  rt::TaskSpec sim_sensors{"sim_sensors", rt::kNanosPerSecond / 30, rt::from_millis(20), 84};
  rt::TaskSpec sensing{"sensing", rt::kNanosPerSecond / 30, rt::from_millis(10), 80};
  rt::TaskSpec localization{"localization", rt::kNanosPerSecond / 30, rt::from_millis(30), 70};
  rt::TaskSpec obstacles{"obstacles", rt::kNanosPerSecond / 30, rt::from_millis(30), 65};
  rt::TaskSpec control{"control", rt::from_millis(40), rt::from_millis(10), 60};  // + every obstacle list
  rt::TaskSpec planning{"planning", rt::from_millis(200), rt::from_millis(100), 50};
  rt::TaskSpec mission{"mission", rt::from_millis(100), rt::from_millis(50), 40};
  rt::TaskSpec escape{"escape", rt::from_millis(40), rt::from_millis(10), 60};  // + every scan
  rt::TaskSpec teleop{"teleop", rt::from_millis(20), rt::from_millis(10), 60};
  // Judges whether the robot over ROS is still there (base ros only); reads atomics, never ROS.
  rt::TaskSpec ros_link{"ros_link", rt::from_millis(20), rt::from_millis(10), 30};
  // Fast enough for the safety monitor's heartbeat watchdog (heartbeat_max_age 0.25 s).
  rt::TaskSpec health{"health", rt::from_millis(50), rt::from_millis(20), 20};

  std::vector<rt::TaskSpec*> all() {
    return {&safety,   &sim_base, &sim_sensors, &sensing, &localization, &obstacles, &control,
            &planning, &mission,  &escape,      &teleop,  &ros_link,     &health};
  }
};

}  // namespace pp::system
