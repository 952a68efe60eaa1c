// A program asks the simulator to open the closed door it stands in front of (the course
// simulator's door bell, emc::IO::sendOpendoorRequest). Queued; the simulator judges "in front".
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct OpenDoorRequest {
  Header header;
};

}  // namespace pp::msgs
