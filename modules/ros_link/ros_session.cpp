// roscpp start-up and shutdown for the whole process.
#include "ros_link/ros_session.hpp"

#include <ros/master.h>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

namespace pp::ros_link {
namespace {
std::mutex g_mutex;
bool g_started = false;
std::atomic<uint64_t> g_master_epoch{0};
}  // namespace

void note_master_back() noexcept { g_master_epoch.fetch_add(1); }
uint64_t master_epoch() noexcept { return g_master_epoch.load(); }

std::string master_uri() { return ros::master::getURI(); }

bool master_reachable() { return ros::master::check(); }

Result<bool> start_ros(const std::string& node_name, double wait_s) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_started) return true;
  ros::M_string remappings;
  ros::init(remappings, node_name, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  // A master call fails after this instead of retrying for ever (roscpp's default).
  ros::master::setRetryTimeout(ros::WallDuration(1.0));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  bool said = false;
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return Error{"no ROS master at " + master_uri() +
                   " (ROS_MASTER_URI): start roscore (or the picopilot-roscore unit), or set "
                   "ROS_MASTER_URI to the robot's master"};
    }
    if (!said) {
      std::printf("picopilot: waiting for the ROS master at %s\n", master_uri().c_str());
      std::fflush(stdout);
      said = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ros::start();
  g_started = true;
  return true;
}

void stop_ros() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_started) return;
  ros::shutdown();
  g_started = false;
}

}  // namespace pp::ros_link
