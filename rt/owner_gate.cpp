// OwnerGate: the first publisher owns the topic until it has been silent for the lapse.
#include "rt/owner_gate.hpp"

namespace pp::rt {

bool OwnerGate::admit(Origin from, Nanos now) noexcept {
  if (from != owner_ && owner_ != kAnyOrigin && now - owner_heard_ < lapse_) {
    ++refused_;
    return false;
  }
  if (from != owner_) {
    if (owner_ != kAnyOrigin) ++changes_;
    owner_ = from;
  }
  owner_heard_ = now;
  return true;
}

}  // namespace pp::rt
