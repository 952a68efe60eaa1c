// A datagram socket standing in for systemd's notification socket (NOTIFY_SOCKET): what a
// Type=notify service sends (READY=1, WATCHDOG=1, STATUS=..., STOPPING=1) arrives here.
#pragma once

#include <string>
#include <vector>

namespace pp::test {

class FakeSystemd {
 public:
  // Binds /tmp/picopilot_notify_<tag>_<pid>.
  explicit FakeSystemd(const std::string& tag);
  ~FakeSystemd();
  FakeSystemd(const FakeSystemd&) = delete;
  FakeSystemd& operator=(const FakeSystemd&) = delete;

  const std::string& path() const { return path_; }
  bool bound() const { return bound_; }
  // The next message waiting, or "" (never blocks).
  std::string receive();
  // Every message waiting.
  std::vector<std::string> receive_all();

 private:
  int fd_ = -1;
  bool bound_ = false;
  std::string path_;
};

}  // namespace pp::test
