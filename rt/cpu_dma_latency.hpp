// Holds /dev/cpu_dma_latency at a value while in scope, as cyclictest does: with the request open,
// the kernel keeps the CPUs out of idle states whose exit latency is above it, which otherwise adds
// to every wake-up of a real-time thread. The kernel drops the request when the file is closed.
#pragma once

#include <cstdint>
#include <string>

namespace pp::rt {

class CpuDmaLatency {
 public:
  // microseconds < 0: asks nothing (held() false, no error).
  explicit CpuDmaLatency(int32_t microseconds) noexcept;
  ~CpuDmaLatency();
  CpuDmaLatency(const CpuDmaLatency&) = delete;
  CpuDmaLatency& operator=(const CpuDmaLatency&) = delete;

  bool held() const noexcept { return fd_ >= 0; }
  int32_t value() const noexcept { return value_; }
  // Why it is not held (cannot open or write the file), empty when held or not asked.
  const std::string& error() const noexcept { return error_; }

 private:
  int fd_ = -1;
  int32_t value_ = -1;
  std::string error_;
};

}  // namespace pp::rt
