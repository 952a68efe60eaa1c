// One publisher at a time on a topic that must have a single writer (the request to the safety
// monitor: the controller, teleop or the emc program that holds it). The first publisher heard owns
// the topic; samples from any other are refused while the owner keeps talking. An owner silent for
// `lapse` loses the topic to the next publisher heard: a controller that crashed and was restarted
// comes back with a new publisher, and the old one has gone quiet (the safety monitor brakes once a
// request is older than its command_max_age, so `lapse` is set to that).
#pragma once

#include <cstdint>

#include "rt/bus.hpp"
#include "rt/clock.hpp"

namespace pp::rt {

class OwnerGate {
 public:
  explicit OwnerGate(Nanos lapse) noexcept : lapse_(lapse) {}

  // True if a sample from `from`, taken at `now`, is the owner's (or makes `from` the owner).
  bool admit(Origin from, Nanos now) noexcept;

  Origin owner() const noexcept { return owner_; }  // kAnyOrigin before the first sample
  uint64_t refused() const noexcept { return refused_; }
  uint64_t owner_changes() const noexcept { return changes_; }

 private:
  Nanos lapse_;
  Origin owner_ = kAnyOrigin;
  Nanos owner_heard_ = 0;
  uint64_t refused_ = 0;
  uint64_t changes_ = 0;
};

}  // namespace pp::rt
