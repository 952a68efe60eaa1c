// Mission state changes and announcements ("I arrived at cabinet 4"), queued, never dropped silently.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

// ended: the controlling program has finished (an emc program's ~IO); the run stops.
enum class MissionEventKind : uint8_t { state, announcement, success, failure, ended };

struct MissionEvent {
  Header header;
  MissionEventKind kind = MissionEventKind::state;
  int32_t cabinet = -1;  // for announcements: the cabinet the robot says it is at
  char text[128] = {};
};

}  // namespace pp::msgs
