// A ROS master of the test's own: roscore on a free loopback port, with ROS_MASTER_URI, ROS_IP and
// ROS_HOME set in this process's environment, so that the processes the test starts (and roscpp
// in the test itself) talk to it and to nothing else.
#pragma once

#include <memory>
#include <string>

#include "child_process.hpp"

namespace pp::test {

class RosMaster {
 public:
  // Starts roscore with its log under `dir`; up() tells whether it answers within 20 s.
  explicit RosMaster(const std::string& dir);
  ~RosMaster();  // SIGINT (roscore stops its children), then SIGKILL

  bool up() const { return up_; }
  // Stops the master (the ROS graph loses it; connections between nodes stay), and starts a new
  // one on the same port, which knows nothing of the nodes that were there.
  void stop();
  bool start();
  int port() const { return port_; }
  std::string uri() const { return "http://127.0.0.1:" + std::to_string(port_); }

 private:
  int port_ = 0;
  std::string dir_;
  bool up_ = false;
  std::unique_ptr<ChildProcess> roscore_;
};

}  // namespace pp::test
