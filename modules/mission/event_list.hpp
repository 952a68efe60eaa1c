// The events one mission step produced (state changes, announcements, the end), in order.
// Fixed capacity so a step never allocates; the node prints and publishes them.
#pragma once

#include <cstdarg>
#include <cstdint>

#include "msgs/mission_event.hpp"

namespace pp::mission {

enum class MissionStatus : uint8_t { running, success, failure };

class EventList {
 public:
  static constexpr int kCapacity = 8;

  int size() const noexcept { return count_; }
  bool empty() const noexcept { return count_ == 0; }
  const msgs::MissionEvent& operator[](int i) const noexcept { return events_[i]; }
  const msgs::MissionEvent* begin() const noexcept { return events_; }
  const msgs::MissionEvent* end() const noexcept { return events_ + count_; }
  // Events that did not fit since construction (a step that says more than kCapacity things).
  uint64_t dropped() const noexcept { return dropped_; }

  void clear() noexcept { count_ = 0; }
  // Appends an event with printf-style text (truncated to the message's buffer).
  bool add(msgs::MissionEventKind kind, int cabinet, int64_t stamp_ns, uint64_t seq, const char* fmt, ...) noexcept
      __attribute__((format(printf, 6, 7)));
  bool add_v(msgs::MissionEventKind kind, int cabinet, int64_t stamp_ns, uint64_t seq, const char* fmt,
             va_list args) noexcept;

 private:
  msgs::MissionEvent events_[kCapacity] = {};
  int count_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace pp::mission
