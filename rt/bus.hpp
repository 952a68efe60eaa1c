// The data bus: typed, zero-copy publish/subscribe over iceoryx 2.0 (loan, publish, take).
// One Bus per process: embedded (RouDi runs inside this process, the iceoryx single-process pattern),
// external (connects to an iox-roudi started with config/roudi.toml) or in_process (no RouDi, no
// shared memory: topics in this process only, rt/inproc_bus.hpp; for lockstep runs and tests that
// need no other process, so they need no machine-wide lock either). Latest-value topics keep
// the newest sample (publisher history 1); queued topics deliver every sample in order.
// Real-time paths: publish, publish_in_place, update, drain, latest, age never allocate or block
// (in-process: they copy the sample under its topic's priority-inheriting lock, held for the copy).
// Every sample names its publisher (Origin): a subscriber can take samples from one publisher only
// and refuse the rest, so a stray program on the bus cannot feed the safety monitor or the base.
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/result.hpp"
#include "iceoryx_posh/mepoo/chunk_header.hpp"
#include "iceoryx_posh/popo/publisher.hpp"
#include "iceoryx_posh/popo/untyped_subscriber.hpp"
#include "msgs/topics.hpp"
#include "rt/clock.hpp"
#include "rt/inproc_bus.hpp"
#include "rt/waitset.hpp"

namespace pp::rt {

enum class BusMode { embedded, external, in_process };
const char* to_string(BusMode mode) noexcept;
// "embedded" or "external" (the --bus option and the configuration; in_process is chosen by code).
std::optional<BusMode> parse_bus_mode(const std::string& text) noexcept;
// The mode of this process's Bus while one exists (what a WaitSet is made for).
std::optional<BusMode> process_bus_mode() noexcept;

// One iceoryx mempool: chunks of `payload_bytes` (the message, without iceoryx's chunk header).
struct MemPool {
  uint32_t payload_bytes;
  uint32_t count;
};
// The pools the embedded RouDi creates; config/roudi.toml lists the same for iox-roudi.
const std::vector<MemPool>& bus_mempools();
// Smallest pool chunk that holds `bytes` (0 if none does).
uint32_t mempool_for(std::size_t bytes);

// Who holds the iceoryx lock file `path` (default: RouDi's /tmp/iox-unique-roudi.lock), e.g.
// "pid 1234 iox-roudi"; nothing when no one holds it.
std::optional<std::string> lock_holder(const std::string& path);
std::string roudi_lock_path();

class Bus {
 public:
  // Starts the bus. Errors (never a crash or a hang): another RouDi already runs (embedded), no
  // RouDi runs (external), another process already uses app_name (iceoryx modes), a Bus already
  // exists here.
  // extra_pools: embedded only, more mempools beside bus_mempools() for this process's RouDi
  // (the bus benchmark's megabyte payloads; every other run passes none, so the shared memory stays
  // small). Larger than every pool of bus_mempools(), in increasing size.
  static pp::Result<std::unique_ptr<Bus>> start(BusMode mode, const std::string& app_name,
                                                const std::vector<MemPool>& extra_pools = {});
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  BusMode mode() const noexcept { return mode_; }
  const std::string& app_name() const noexcept { return app_name_; }

  // RouDi connects new ports at once but removes destroyed ones only in its discovery loop
  // (every 100 ms); until then a destroyed publisher's history can still reach a new subscriber.
  // settle() removes them now (embedded) or waits two discovery intervals (external). Publishers
  // and subscribers call it from their destructors in embedded mode, where it is cheap.
  void settle() noexcept;

  // Chunks in use now, summed over this bus's mempools (publishers' histories, subscriber queues,
  // held samples, loans): with no port alive it is back to its value before the first one, so a
  // soak can see leaked chunks. Embedded mode only (nullopt when RouDi runs in another process,
  // or on an in-process bus). Start-up and test code: not for real-time paths.
  std::optional<uint64_t> used_chunks() const;

  // The in-process topics (in_process mode; nullptr otherwise).
  inproc::Registry* in_process() noexcept { return local_.get(); }

 private:
  struct Embedded;
  Bus(BusMode mode, std::string app_name);

  BusMode mode_;
  std::string app_name_;
  std::unique_ptr<Embedded> embedded_;
  std::unique_ptr<inproc::Registry> local_;
};

// Who published a sample: the publishing port's id, unique on the bus (iceoryx's UniquePortId,
// which RouDi hands out and writes into every chunk header).
using Origin = uint64_t;
constexpr Origin kAnyOrigin = 0;  // iceoryx's invalid port id: no publisher has it

// iceoryx names a topic by three strings; ours are ("picopilot", topic name, "v1").
iox::capro::ServiceDescription service_for(const char* topic_name);

template <typename T>
class Publisher {
  static_assert(std::is_trivially_copyable_v<T>, "bus messages must be trivially copyable");

 public:
  Publisher(Bus& bus, msgs::Topic<T> topic) : bus_(bus), topic_(topic.name) {
    if (inproc::Registry* local = bus.in_process()) {
      local_ = std::make_unique<inproc::PublisherPort>(*local, topic.name, sizeof(T));
    } else {
      pub_ = std::make_unique<iox::popo::Publisher<T>>(service_for(topic.name), options());
    }
  }
  ~Publisher() {
    pub_.reset();
    local_.reset();
    if (bus_.mode() == BusMode::embedded) bus_.settle();
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  // Sets msg.header.seq (the caller sets header.stamp_ns) and copies msg into a loaned chunk.
  // False if no chunk was free (the message is lost; subscribers see the sequence gap).
  bool publish(T& msg) noexcept {
    msg.header.seq = ++seq_;
    if (local_) {
      local_->publish(&msg);
      return true;
    }
    return loan_and_publish([&msg](T& sample) { sample = msg; });
  }

  // Zero copy: loans a chunk holding a default T, calls fill(T&) on it, stamps seq and publishes
  // (in-process, the port's buffer, then copied to each subscriber as publish does).
  template <typename F>
  bool publish_in_place(F&& fill) noexcept {
    const uint64_t seq = ++seq_;
    if (local_) {
      T* sample = new (local_->loan()) T();  // the port's own buffer, as iceoryx's loan makes a T
      fill(*sample);
      sample->header.seq = seq;
      local_->publish(sample);
      return true;
    }
    return loan_and_publish([&fill, seq](T& sample) {
      fill(sample);
      sample.header.seq = seq;
    });
  }

  // What subscribers see as this publisher's Origin.
  Origin origin() const noexcept { return local_ ? local_->origin() : static_cast<Origin>(pub_->getUid()); }
  uint64_t sequence() const noexcept { return seq_; }  // last sequence number handed out
  uint64_t failures() const noexcept { return failures_; }
  bool has_subscribers() noexcept { return local_ ? local_->has_subscribers() : pub_->hasSubscribers(); }
  const char* topic() const noexcept { return topic_; }

 private:
  static iox::popo::PublisherOptions options() {
    iox::popo::PublisherOptions o;
    o.historyCapacity = 1;  // a late subscriber to a latest-value topic gets the current value
    o.subscriberTooSlowPolicy = iox::popo::ConsumerTooSlowPolicy::DISCARD_OLDEST_DATA;
    return o;
  }

  // iceoryx modes: loans a chunk, lets write(T&) fill it and publishes it; counts a failed loan.
  template <typename F>
  bool loan_and_publish(F&& write) noexcept {
    auto loaned = pub_->loan();
    if (loaned.has_error()) {
      ++failures_;
      return false;
    }
    auto& sample = loaned.value();
    write(*sample.get());
    sample.publish();
    return true;
  }

  Bus& bus_;
  const char* topic_;
  std::unique_ptr<iox::popo::Publisher<T>> pub_;  // iceoryx modes
  std::unique_ptr<inproc::PublisherPort> local_;  // in_process
  uint64_t seq_ = 0;
  uint64_t failures_ = 0;
};

enum class QueueKind {
  latest,  // state: keep the newest; the subscriber asks for the publisher's last sample on joining
  queued,  // events: every sample in order, up to `depth` pending; no history on joining
};

// What an executor needs from any subscriber: is a sample waiting, and a WaitSet to wake on.
class SubscriberBase {
 public:
  explicit SubscriberBase(const char* topic) noexcept : topic_(topic) {}
  virtual ~SubscriberBase() = default;
  SubscriberBase(const SubscriberBase&) = delete;
  SubscriberBase& operator=(const SubscriberBase&) = delete;

  virtual bool has_data() const noexcept = 0;
  // True once connected to a publisher.
  virtual bool subscribed() const noexcept = 0;
  // Wakes `ws` whenever a sample arrives (an event attachment; one WaitSet per subscriber).
  virtual bool attach(WaitSet& ws) noexcept = 0;

  const char* topic() const noexcept { return topic_; }
  uint64_t received() const noexcept { return received_; }  // samples taken
  uint64_t missed() const noexcept { return missed_; }      // sequence gaps: samples never seen
  uint64_t refused() const noexcept { return refused_; }    // from a publisher not accepted

  // Takes only samples published by `origin` (kAnyOrigin, the default: every sample). Any other
  // is released unread, counted in refused() and never becomes latest().
  void accept_only(Origin origin) noexcept { accepted_ = origin; }

 protected:
  bool accepts(Origin from) noexcept {
    if (accepted_ == kAnyOrigin || from == accepted_) return true;
    ++refused_;
    return false;
  }
  void note_sequence(uint64_t seq) noexcept {
    // A sequence at or below the last one means the publisher restarted: a new stream, no gap.
    if (last_seq_ != 0 && seq > last_seq_ + 1) missed_ += seq - last_seq_ - 1;
    last_seq_ = seq;
    ++received_;
  }

 private:
  const char* topic_;
  uint64_t last_seq_ = 0;
  uint64_t received_ = 0;
  uint64_t missed_ = 0;
  uint64_t refused_ = 0;
  Origin accepted_ = kAnyOrigin;
};

template <typename T>
class Subscriber final : public SubscriberBase {
  static_assert(std::is_trivially_copyable_v<T>, "bus messages must be trivially copyable");

 public:
  // depth: how many samples may wait (iceoryx drops the oldest beyond it; missed() shows it).
  Subscriber(Bus& bus, msgs::Topic<T> topic, QueueKind kind = QueueKind::latest, uint32_t depth = 1)
      : SubscriberBase(topic.name), bus_(bus) {
    if (inproc::Registry* local = bus.in_process()) {
      local_ =
          std::make_unique<inproc::SubscriberPort>(*local, topic.name, sizeof(T), depth, kind == QueueKind::latest);
    } else {
      sub_ = std::make_unique<iox::popo::UntypedSubscriber>(service_for(topic.name), options(kind, depth));
    }
  }
  ~Subscriber() override {
    if (latest_ != nullptr && sub_) sub_->release(latest_);
    sub_.reset();
    local_.reset();
    if (bus_.mode() == BusMode::embedded) bus_.settle();
  }

  // Takes everything pending and keeps the newest sample (holding its chunk, no copy).
  // True if something new arrived.
  bool update() noexcept {
    bool got = false;
    while (const T* m = take()) {
      keep(m);
      got = true;
    }
    return got;
  }

  // Calls on_sample(const T&) for every pending sample in order; the last becomes latest().
  template <typename F>
  std::size_t drain(F&& on_sample) noexcept {
    std::size_t n = 0;
    while (const T* m = take()) {
      on_sample(*m);
      keep(m);
      ++n;
    }
    return n;
  }

  // drain(), and on_sample(const T&, Origin) also learns who published each sample.
  template <typename F>
  std::size_t drain_from(F&& on_sample) noexcept {
    std::size_t n = 0;
    Origin from = kAnyOrigin;
    while (const T* m = take(from)) {
      on_sample(*m, from);
      keep(m);
      ++n;
    }
    return n;
  }

  // The newest sample taken so far; valid until the next update()/drain(). nullptr if none.
  const T* latest() const noexcept { return latest_; }
  // now - latest()->header.stamp_ns, or kNever if no sample was taken yet.
  Nanos age(Nanos now) const noexcept { return latest_ != nullptr ? now - latest_->header.stamp_ns : kNever; }

  bool has_data() const noexcept override { return local_ ? local_->has_data() : sub_->hasData(); }
  bool subscribed() const noexcept override {
    if (local_) return local_->subscribed();
    return sub_->getSubscriptionState() == iox::SubscribeState::SUBSCRIBED;
  }
  bool attach(WaitSet& ws) noexcept override {
    if (local_) return ws.in_process() != nullptr && local_->attach(*ws.in_process());
    return ws.iceoryx() != nullptr &&
           !ws.iceoryx()->attachEvent(*sub_, iox::popo::SubscriberEvent::DATA_RECEIVED).has_error();
  }

 private:
  static iox::popo::SubscriberOptions options(QueueKind kind, uint32_t depth) {
    iox::popo::SubscriberOptions o;
    o.queueCapacity = depth == 0 ? 1 : depth;
    o.historyRequest = kind == QueueKind::latest ? 1 : 0;
    o.queueFullPolicy = iox::popo::QueueFullPolicy::DISCARD_OLDEST_DATA;
    return o;
  }

  static Origin origin_of(const void* payload) noexcept {
    return static_cast<Origin>(iox::mepoo::ChunkHeader::fromUserPayload(payload)->originId());
  }
  // The next accepted sample and who published it (refused ones are released on the way), or
  // nullptr. In-process, the sample is a copy in the port's hold buffer that latest_ is not in.
  const T* take(Origin& from) noexcept {
    while (true) {
      const void* payload = nullptr;
      if (local_) {
        payload = local_->take(latest_, from);
        if (payload == nullptr) return nullptr;
      } else {
        auto taken = sub_->take();
        if (taken.has_error()) return nullptr;
        payload = taken.value();
        from = origin_of(payload);
      }
      if (!accepts(from)) {
        if (sub_) sub_->release(payload);
        continue;
      }
      const T* m = static_cast<const T*>(payload);
      note_sequence(m->header.seq);
      return m;
    }
  }
  const T* take() noexcept {
    Origin from = kAnyOrigin;
    return take(from);
  }
  void keep(const T* m) noexcept {
    if (latest_ != nullptr && sub_) sub_->release(latest_);
    latest_ = m;
  }

  // Untyped, so the held chunk is a plain pointer released by hand (the payload is a T: the
  // topic's type is fixed by msgs::Topic<T>).
  Bus& bus_;
  std::unique_ptr<iox::popo::UntypedSubscriber> sub_;  // iceoryx modes
  std::unique_ptr<inproc::SubscriberPort> local_;      // in_process
  const T* latest_ = nullptr;
};

// Waits (real time, up to timeout_ms) until every subscriber in the list is connected.
bool wait_subscribed(const std::vector<const SubscriberBase*>& subscribers, int64_t timeout_ms);

}  // namespace pp::rt
