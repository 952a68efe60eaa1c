// RosMaster: a free port from the kernel, roscore on it, and a TCP connect loop until it listens.
#include "ros_master.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace pp::test {
namespace {

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a = loopback(0);
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

bool listening(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a = loopback(port);
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

RosMaster::RosMaster(const std::string& dir) : port_(free_loopback_port()), dir_(dir) {
  std::filesystem::create_directories(dir + "/ros_home");
  ::setenv("ROS_MASTER_URI", uri().c_str(), 1);
  ::setenv("ROS_IP", "127.0.0.1", 1);
  ::unsetenv("ROS_HOSTNAME");
  ::setenv("ROS_HOME", (dir + "/ros_home").c_str(), 1);
  start();
}

RosMaster::~RosMaster() { stop(); }

bool RosMaster::start() {
  roscore_ = std::make_unique<ChildProcess>(std::vector<std::string>{"/usr/bin/roscore", "-p", std::to_string(port_)},
                                            dir_ + "/roscore.log");
  up_ = false;
  for (int i = 0; i < 200 && roscore_->started() && !up_; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    up_ = listening(port_);
  }
  return up_;
}

void RosMaster::stop() {
  if (!roscore_) return;
  roscore_->signal(SIGINT);
  roscore_->wait(10.0);
  roscore_.reset();
  up_ = false;
}

}  // namespace pp::test
