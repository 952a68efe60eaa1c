// What a thread waits on for its subscribers' samples (the executors, the ROS base's sender, the
// benchmarks): an iceoryx WaitSet on an iceoryx bus, an in-process one on an in-process bus, chosen
// by the Bus of this process (one per process), so a WaitSet is made after the Bus has started.
#pragma once

#include <memory>

#include "iceoryx_posh/popo/wait_set.hpp"
#include "rt/clock.hpp"
#include "rt/inproc_bus.hpp"

namespace pp::rt {

class WaitSet {
 public:
  WaitSet();
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  // Returns when an attached subscriber got a sample since the last wait, when marked for
  // destruction, or after timeout (real time).
  void timed_wait(Nanos timeout) noexcept;
  // Wakes the waiter, and every later wait returns at once (any thread; the executor's stop).
  void mark_for_destruction() noexcept;

  // The backend: exactly one is not null. iceoryx() is also for raw iceoryx ports (benchmarks).
  iox::popo::WaitSet<>* iceoryx() noexcept { return iox_.get(); }
  inproc::WaitSet* in_process() noexcept { return local_.get(); }

 private:
  std::unique_ptr<iox::popo::WaitSet<>> iox_;
  std::unique_ptr<inproc::WaitSet> local_;
};

}  // namespace pp::rt
