// Formatting of mission events into their fixed-size messages.
#include "mission/event_list.hpp"

#include <cstdio>

namespace pp::mission {

bool EventList::add(msgs::MissionEventKind kind, int cabinet, int64_t stamp_ns, uint64_t seq, const char* fmt,
                    ...) noexcept {
  va_list args;
  va_start(args, fmt);
  const bool ok = add_v(kind, cabinet, stamp_ns, seq, fmt, args);
  va_end(args);
  return ok;
}

bool EventList::add_v(msgs::MissionEventKind kind, int cabinet, int64_t stamp_ns, uint64_t seq, const char* fmt,
                      va_list args) noexcept {
  if (count_ >= kCapacity) {
    ++dropped_;
    return false;
  }
  msgs::MissionEvent& e = events_[count_++];
  e = msgs::MissionEvent{};
  e.header.stamp_ns = stamp_ns;
  e.header.seq = seq;
  e.kind = kind;
  e.cabinet = cabinet;
  std::vsnprintf(e.text, sizeof(e.text), fmt, args);
  return true;
}

}  // namespace pp::mission
