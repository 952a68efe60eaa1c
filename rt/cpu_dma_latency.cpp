// The PM QoS request: the value written as a binary 32-bit integer, the descriptor kept open.
#include "rt/cpu_dma_latency.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace pp::rt {

namespace {
constexpr const char* kPath = "/dev/cpu_dma_latency";
}

CpuDmaLatency::CpuDmaLatency(int32_t microseconds) noexcept : value_(microseconds) {
  if (microseconds < 0) return;
  const int fd = ::open(kPath, O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    error_ = std::string("cannot open ") + kPath + ": " + std::strerror(errno);
    return;
  }
  if (::write(fd, &microseconds, sizeof microseconds) != static_cast<ssize_t>(sizeof microseconds)) {
    error_ = std::string("cannot write ") + kPath + ": " + std::strerror(errno);
    ::close(fd);
    return;
  }
  fd_ = fd;
}

CpuDmaLatency::~CpuDmaLatency() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace pp::rt
