// The safety reflex over ROS for `picopilot-bench e2e --base ros` (e2e_latency.hpp says what it
// measures).
#pragma once

#include "bench/e2e_latency.hpp"

namespace pp::bench {

// Adds the series "ros_reflex" (and notes) to s. Starts ROS (the master at ROS_MASTER_URI) and a
// `picopilot ros-sim` child process; everything it started is gone when it returns.
void run_ros_reflex(rt::Bus& bus, const system::Parameters& parameters, const E2eOptions& o, const Progress& progress,
                    Section& s);

}  // namespace pp::bench
