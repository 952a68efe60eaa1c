// The in-process topics: a registry of named topics, each with its publishers (and their history
// of one sample) and its subscribers (a ring of `depth` samples each), guarded by one
// priority-inheriting mutex per topic, so a SCHED_FIFO reader never waits behind a preempted
// writer for longer than a copy. Attaching and detaching WaitSets takes one process-wide mutex
// first (start-up and shut-down only), then the topic's.
#include "rt/inproc_bus.hpp"

#include <poll.h>
#include <pthread.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <utility>

namespace pp::rt::inproc {

namespace {
std::mutex g_attach;  // WaitSet <-> SubscriberPort links; always taken before a topic's lock

std::size_t slot_bytes(std::size_t bytes) {
  return (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t) * sizeof(std::max_align_t);
}
std::unique_ptr<std::max_align_t[]> buffer(std::size_t bytes) {
  // Value-initialized: a buffer is never read before it is written, but zeros are easier to debug.
  return std::make_unique<std::max_align_t[]>(slot_bytes(bytes) / sizeof(std::max_align_t) + 1);
}
template <typename P>
void erase_one(std::vector<P*>& ports, P* port) {
  ports.erase(std::remove(ports.begin(), ports.end(), port), ports.end());
}
}  // namespace

struct Topic {
  Topic() {
    pthread_mutexattr_t attr;
    pthread_mutexattr_init(&attr);
    pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT);
    pthread_mutex_init(&mutex, &attr);
    pthread_mutexattr_destroy(&attr);
  }
  ~Topic() { pthread_mutex_destroy(&mutex); }
  Topic(const Topic&) = delete;
  Topic& operator=(const Topic&) = delete;

  pthread_mutex_t mutex{};
  std::vector<PublisherPort*> publishers;
  std::vector<SubscriberPort*> subscribers;
};

namespace {
class Locked {
 public:
  explicit Locked(Topic& t) noexcept : t_(t) { pthread_mutex_lock(&t_.mutex); }
  ~Locked() { pthread_mutex_unlock(&t_.mutex); }
  Locked(const Locked&) = delete;
  Locked& operator=(const Locked&) = delete;

 private:
  Topic& t_;
};
}  // namespace

struct Registry::Impl {
  std::mutex mutex;
  std::map<std::pair<std::string, std::size_t>, std::unique_ptr<Topic>> topics;
  std::atomic<uint64_t> origins{0};
};

Registry::Registry() : impl_(std::make_unique<Impl>()) {}
Registry::~Registry() = default;

Topic& Registry::topic(const char* name, std::size_t bytes) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto& t = impl_->topics[{name, bytes}];
  if (!t) t = std::make_unique<Topic>();
  return *t;
}

uint64_t Registry::next_origin() noexcept { return impl_->origins.fetch_add(1) + 1; }

WaitSet::WaitSet() : fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {}

WaitSet::~WaitSet() {
  std::lock_guard<std::mutex> links(g_attach);
  for (SubscriberPort* port : attached_) {
    Locked lock(port->topic_);
    port->waitset_ = nullptr;
  }
  if (fd_ >= 0) ::close(fd_);
}

void WaitSet::notify() noexcept {
  const uint64_t one = 1;
  // EAGAIN only when the counter is near overflow: the waiter is woken anyway.
  (void)!::write(fd_, &one, sizeof one);
}

void WaitSet::mark_for_destruction() noexcept {
  marked_.store(true);
  notify();
}

void WaitSet::timed_wait(Nanos timeout) noexcept {
  if (marked_.load()) return;
  pollfd p{fd_, POLLIN, 0};
  const Nanos t = std::max<Nanos>(timeout, 0);
  const timespec ts{static_cast<time_t>(t / kNanosPerSecond), static_cast<long>(t % kNanosPerSecond)};
  if (::ppoll(&p, 1, &ts, nullptr) > 0 && !marked_.load()) {
    uint64_t count = 0;
    (void)!::read(fd_, &count, sizeof count);  // takes the wake-up (the latch)
  }
}

PublisherPort::PublisherPort(Registry& registry, const char* topic, std::size_t bytes)
    : topic_(registry.topic(topic, bytes)),
      bytes_(bytes),
      origin_(registry.next_origin()),
      scratch_(buffer(bytes)),
      history_(buffer(bytes)) {
  Locked lock(topic_);
  topic_.publishers.push_back(this);
}

PublisherPort::~PublisherPort() {
  // The history goes with the publisher; samples already queued at subscribers stay (as in iceoryx).
  Locked lock(topic_);
  erase_one(topic_.publishers, this);
}

void PublisherPort::publish(const void* sample) noexcept {
  Locked lock(topic_);
  std::memcpy(history_.get(), sample, bytes_);
  has_history_ = true;
  for (SubscriberPort* s : topic_.subscribers) s->push(sample, origin_);
}

bool PublisherPort::has_subscribers() const noexcept {
  Locked lock(topic_);
  return !topic_.subscribers.empty();
}

SubscriberPort::SubscriberPort(Registry& registry, const char* topic, std::size_t bytes, uint32_t depth, bool history)
    : topic_(registry.topic(topic, bytes)),
      bytes_(bytes),
      stride_(slot_bytes(bytes)),
      depth_(depth == 0 ? 1 : depth),
      ring_(buffer(slot_bytes(bytes) * (depth == 0 ? 1 : depth))),
      origins_(depth == 0 ? 1 : depth, 0),
      hold_{buffer(bytes), buffer(bytes)} {
  Locked lock(topic_);
  topic_.subscribers.push_back(this);
  if (!history) return;
  for (const PublisherPort* p : topic_.publishers) {
    if (p->has_history_) push(p->history_.get(), p->origin_);
  }
}

SubscriberPort::~SubscriberPort() {
  std::lock_guard<std::mutex> links(g_attach);
  Locked lock(topic_);
  erase_one(topic_.subscribers, this);
  if (waitset_ != nullptr) erase_one(waitset_->attached_, this);
}

std::byte* SubscriberPort::slot(uint32_t i) noexcept {
  return reinterpret_cast<std::byte*>(ring_.get()) + static_cast<std::size_t>(i) * stride_;
}

void SubscriberPort::push(const void* sample, uint64_t origin) noexcept {
  if (count_ == depth_) {  // full: drop the oldest, as iceoryx's DISCARD_OLDEST_DATA
    head_ = (head_ + 1) % depth_;
    --count_;
  }
  const uint32_t i = (head_ + count_) % depth_;
  std::memcpy(slot(i), sample, bytes_);
  origins_[i] = origin;
  ++count_;
  if (waitset_ != nullptr) waitset_->notify();
}

const void* SubscriberPort::take(const void* held, uint64_t& origin) noexcept {
  std::max_align_t* into = hold_[0].get() == held ? hold_[1].get() : hold_[0].get();
  Locked lock(topic_);
  if (count_ == 0) return nullptr;
  std::memcpy(into, slot(head_), bytes_);
  origin = origins_[head_];
  head_ = (head_ + 1) % depth_;
  --count_;
  return into;
}

bool SubscriberPort::has_data() const noexcept {
  Locked lock(topic_);
  return count_ > 0;
}

bool SubscriberPort::subscribed() const noexcept {
  Locked lock(topic_);
  return !topic_.publishers.empty();
}

bool SubscriberPort::attach(WaitSet& ws) noexcept {
  std::lock_guard<std::mutex> links(g_attach);
  {
    Locked lock(topic_);
    if (waitset_ != nullptr || ws.fd_ < 0) return false;
    waitset_ = &ws;
    if (count_ > 0) ws.notify();  // data already waiting wakes the first wait, as iceoryx does
  }
  ws.attached_.push_back(this);
  return true;
}

}  // namespace pp::rt::inproc
