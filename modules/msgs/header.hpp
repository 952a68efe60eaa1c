// The stamp and sequence number every bus message starts with, so a reader can tell stale or
// missing data: stamp is the publisher's clock (monotonic or simulated) in nanoseconds.
#pragma once

#include <cstdint>
#include <cstring>

namespace pp::msgs {

struct Header {
  int64_t stamp_ns = 0;  // time of the data (for sensor data: time of measurement)
  uint64_t seq = 0;      // per publisher, starts at 1, +1 per sample
};

// Copies a C string into a fixed buffer, always terminated.
template <std::size_t N>
inline void copy_text(char (&dst)[N], const char* src) noexcept {
  std::strncpy(dst, src, N - 1);
  dst[N - 1] = '\0';
}

}  // namespace pp::msgs
