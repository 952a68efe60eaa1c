// FakeSystemd: an AF_UNIX datagram socket, non-blocking, removed with the object.
#include "fake_systemd.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>

namespace pp::test {

FakeSystemd::FakeSystemd(const std::string& tag)
    : path_("/tmp/picopilot_notify_" + tag + "_" + std::to_string(::getpid())) {
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
  ::unlink(path_.c_str());
  bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
}

FakeSystemd::~FakeSystemd() {
  if (fd_ >= 0) ::close(fd_);
  ::unlink(path_.c_str());
}

std::string FakeSystemd::receive() {
  char buf[512];
  const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

std::vector<std::string> FakeSystemd::receive_all() {
  std::vector<std::string> out;
  for (std::string m = receive(); !m.empty(); m = receive()) out.push_back(m);
  return out;
}

}  // namespace pp::test
