// ROS 1 in this process: ros::init once, the master looked for with a clear error instead of
// roscpp's endless "waiting for master", and no SIGINT handler of roscpp's (picopilot has its own).
#pragma once

#include <cstdint>
#include <string>

#include "core/result.hpp"

namespace pp::ros_link {

// Initialises roscpp as node `node_name` and waits up to wait_s for the master at ROS_MASTER_URI.
// Calling it again in the same process does nothing. Errors name the URI and what to start.
Result<bool> start_ros(const std::string& node_name, double wait_s);
// ROS_MASTER_URI as roscpp sees it.
std::string master_uri();
// Whether the master answers now (an XMLRPC call; never from a real-time thread).
bool master_reachable();
// A restarted master knows nothing of this process's topics: whoever sees the master come back
// after a loss calls note_master_back(), and every publisher and subscriber of the process is
// made again (registered with the new master) by the thread that owns it when master_epoch() moved.
void note_master_back() noexcept;
uint64_t master_epoch() noexcept;
// Leaves the ROS graph (publishers and subscribers close); before the process exits.
void stop_ros();

}  // namespace pp::ros_link
