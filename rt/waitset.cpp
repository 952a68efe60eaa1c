// The WaitSet's choice of backend and its forwarding calls.
#include "rt/waitset.hpp"

#include "rt/bus.hpp"

namespace pp::rt {

WaitSet::WaitSet() {
  if (process_bus_mode() == BusMode::in_process) {
    local_ = std::make_unique<inproc::WaitSet>();
  } else {
    iox_ = std::make_unique<iox::popo::WaitSet<>>();  // as before: needs the iceoryx runtime
  }
}

WaitSet::~WaitSet() = default;

void WaitSet::timed_wait(Nanos timeout) noexcept {
  if (local_) {
    local_->timed_wait(timeout);
  } else {
    iox_->timedWait(iox::units::Duration::fromNanoseconds(timeout));
  }
}

void WaitSet::mark_for_destruction() noexcept {
  if (local_) {
    local_->mark_for_destruction();
  } else {
    iox_->markForDestruction();
  }
}

}  // namespace pp::rt
