// The in-process transport behind rt::Publisher and rt::Subscriber on a BusMode::in_process bus:
// topics in this process's own memory, no RouDi and no shared memory, so tests and lockstep runs
// need no machine-wide lock. Same semantics as the iceoryx ports (publisher history 1, queues that
// drop their oldest sample, an origin per publisher). Every buffer is made when a port is made;
// publish and take copy bytes under a short priority-inheriting lock and never allocate.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rt/clock.hpp"

namespace pp::rt::inproc {

struct Topic;
class SubscriberPort;

// The topics of one in-process bus (owned by its rt::Bus). Start-up only: ports look up their
// topic here when they are made.
class Registry {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // The topic of that name and sample size, made on first use. A name with another size is another
  // topic (a type mismatch then connects nothing, as no sample could be read as the other type).
  Topic& topic(const char* name, std::size_t bytes);
  // Origins this bus hands out: 1, 2, ... (0 is kAnyOrigin).
  uint64_t next_origin() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Wakes a waiting thread when a sample reaches an attached subscriber: an eventfd, so the
// publisher's side is one non-blocking write. A wake-up latches until the next wait takes it.
class WaitSet {
 public:
  WaitSet();
  ~WaitSet();  // detaches every subscriber
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  // Returns when a sample came since the last wait (at once if one already did), when marked for
  // destruction, or after timeout.
  void timed_wait(Nanos timeout) noexcept;
  // Every wait from now on returns at once (the executor's stop).
  void mark_for_destruction() noexcept;
  void notify() noexcept;

 private:
  friend class SubscriberPort;
  int fd_;
  std::atomic<bool> marked_{false};
  std::vector<SubscriberPort*> attached_;
};

class PublisherPort {
 public:
  PublisherPort(Registry& registry, const char* topic, std::size_t bytes);
  ~PublisherPort();
  PublisherPort(const PublisherPort&) = delete;
  PublisherPort& operator=(const PublisherPort&) = delete;

  // A buffer of the sample's size for publish_in_place, owned by this port.
  void* loan() noexcept { return scratch_.get(); }
  // Copies the sample into this publisher's history and into every subscriber's queue.
  void publish(const void* sample) noexcept;
  uint64_t origin() const noexcept { return origin_; }
  bool has_subscribers() const noexcept;

 private:
  friend class SubscriberPort;
  Topic& topic_;
  std::size_t bytes_;
  uint64_t origin_;
  std::unique_ptr<std::max_align_t[]> scratch_;
  std::unique_ptr<std::max_align_t[]> history_;
  bool has_history_ = false;
};

class SubscriberPort {
 public:
  // depth: samples that may wait (the oldest is dropped beyond it); history: on joining, take each
  // publisher's last sample.
  SubscriberPort(Registry& registry, const char* topic, std::size_t bytes, uint32_t depth, bool history);
  ~SubscriberPort();
  SubscriberPort(const SubscriberPort&) = delete;
  SubscriberPort& operator=(const SubscriberPort&) = delete;

  // Moves the oldest waiting sample into one of this port's two hold buffers, the one that is not
  // `held` (the sample the caller still reads), and returns it with its origin; nullptr if none.
  const void* take(const void* held, uint64_t& origin) noexcept;
  bool has_data() const noexcept;
  // True while the topic has a publisher.
  bool subscribed() const noexcept;
  // False if this port is already attached to a WaitSet (one each, as with iceoryx).
  bool attach(WaitSet& ws) noexcept;

 private:
  friend class PublisherPort;
  friend class WaitSet;
  // Under the topic's lock.
  void push(const void* sample, uint64_t origin) noexcept;
  std::byte* slot(uint32_t i) noexcept;

  Topic& topic_;
  std::size_t bytes_;
  std::size_t stride_;  // bytes of one slot, rounded up to max_align_t
  uint32_t depth_;
  std::unique_ptr<std::max_align_t[]> ring_;
  std::vector<uint64_t> origins_;
  uint32_t head_ = 0;
  uint32_t count_ = 0;
  std::unique_ptr<std::max_align_t[]> hold_[2];
  WaitSet* waitset_ = nullptr;
};

}  // namespace pp::rt::inproc
