// One paced sender, N blocking receivers, for any payload size; each transport adds its send and
// its receive of one whole payload.
#include "bench/bus_cases.hpp"

#include <fcntl.h>
#include <mqueue.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>

#include "bench/realtime.hpp"
#include "iceoryx_posh/popo/untyped_publisher.hpp"
#include "rt/clock.hpp"

namespace pp::bench {

timespec realtime_in(long nanoseconds) {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  t.tv_sec += nanoseconds / 1'000'000'000;
  t.tv_nsec += nanoseconds % 1'000'000'000;
  if (t.tv_nsec >= 1'000'000'000) {
    t.tv_nsec -= 1'000'000'000;
    ++t.tv_sec;
  }
  return t;
}

bool send_all(int fd, const uint8_t* data, std::size_t bytes) noexcept {
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = ::send(fd, data + done, bytes - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

namespace {

constexpr std::size_t kWarmup = 8;
constexpr rt::Nanos kSpinLead = 300 * 1000;  // busy: the poller spins from this long before a message is due
constexpr std::size_t kKiB = 1024;

// At the start of every payload; the rest is the source's bytes.
struct PayloadHeader {
  rt::Nanos stamp;
  uint64_t seq;
};

const std::vector<uint8_t>& source_bytes(std::size_t bytes) {
  static std::vector<uint8_t> source;
  if (source.size() < bytes) {
    source.resize(bytes);
    for (std::size_t i = 0; i < bytes; ++i) source[i] = static_cast<uint8_t>(i * 131u + 7u);
  }
  return source;
}

// What every transport's sender does before the message goes: the payload copied from its source
// into the outgoing memory (a chunk or a buffer), the stamp written last.
void fill(uint8_t* out, std::size_t bytes, uint64_t seq) noexcept {
  std::memcpy(out, source_bytes(bytes).data(), bytes);
  PayloadHeader h{rt::monotonic_now(), seq};
  std::memcpy(out, &h, sizeof h);
}

PayloadHeader header_of(const void* payload) noexcept {
  PayloadHeader h;
  std::memcpy(&h, payload, sizeof h);
  return h;
}

struct FanResult {
  std::vector<double> latency;  // us, every delivery
  uint64_t lost = 0;
  bool fifo = true;
};

// Sends samples + kWarmup payloads at the rate. Blocking: one thread per subscriber calls
// receive(r, header, false), which blocks up to about 100 ms and is true when a whole payload of r
// arrived. Busy: one thread polls every subscriber in turn with receive(r, header, true), which
// never blocks (no wake-up in the path: what the transport itself costs; one poller, since eight
// spinning threads on a 2-CPU machine would measure the scheduler). Long on purpose, as every
// benchmark runner here: set up, measure and tear down in the order they run.
template <typename Send, typename Receive>
// NOLINTNEXTLINE(readability-function-size)
FanResult run_fan(const BusOptions& o, const BusCase& c, std::size_t samples, bool busy, Send&& send,
                  Receive&& receive) {
  FanResult result;
  const int n = c.subscribers;
  std::vector<std::vector<double>> per(n);
  std::vector<uint64_t> lost(n, 0), last(n, 0);
  std::vector<std::size_t> got(n, 0);
  const int receivers = busy ? 1 : n;
  std::vector<char> fifo(receivers + 1, 0);
  for (auto& v : per) v.reserve(samples);
  std::atomic<int> ready{0};
  std::atomic<bool> sent_all{false};
  auto take = [&](int r, const PayloadHeader& h) {
    const rt::Nanos arrival = rt::monotonic_now();
    if (last[r] != 0 && h.seq > last[r] + 1) lost[r] += h.seq - last[r] - 1;
    last[r] = h.seq;
    if (++got[r] > kWarmup && per[r].size() < samples) per[r].push_back(rt::to_micros(arrival - h.stamp));
  };
  std::vector<std::thread> threads;
  for (int k = 0; k < receivers; ++k) {
    threads.emplace_back([&, k] {
      // Busy: the poller shares the sender's priority (equal SCHED_FIFO threads do not preempt
      // each other); blocking: above it, as in the scan case.
      fifo[k] = o.realtime && make_thread_realtime(busy ? o.priority : o.priority + 1);
      ready.fetch_add(1);
      if (!busy) {
        while (per[k].size() < samples) {
          const bool ended = sent_all.load();
          PayloadHeader h{};
          if (receive(k, h, false)) {
            take(k, h);
          } else if (ended) {
            break;
          }
        }
        return;
      }
      // Between messages the poller sleeps: it spins from kSpinLead before the next one is due
      // (the sender keeps a fixed grid) until every subscriber has it. A thread spinning without
      // pause would use up the real-time bandwidth (sched_rt_runtime_us) and be throttled for tens
      // of milliseconds each second, which the tail would show instead of the transport.
      const rt::Nanos period = static_cast<rt::Nanos>(1e9 / c.rate_hz);
      rt::Nanos idle_since = 0;
      uint64_t newest = 0;
      rt::Nanos newest_stamp = 0;
      for (uint32_t i = 1;; ++i) {
        bool any = false, all_done = true;
        for (int r = 0; r < n; ++r) {
          if (per[r].size() >= samples) continue;
          all_done = false;
          PayloadHeader h{};
          if (receive(r, h, true)) {
            take(r, h);
            any = true;
            if (h.seq > newest) {
              newest = h.seq;
              newest_stamp = h.stamp;
            }
          }
        }
        if (all_done) break;
        if (any) {
          bool all_have_it = true;
          for (int r = 0; r < n; ++r) all_have_it = all_have_it && (last[r] == newest || per[r].size() >= samples);
          if (all_have_it && newest_stamp + period - kSpinLead > rt::monotonic_now()) {
            rt::monotonic_clock().sleep_until(newest_stamp + period - kSpinLead);
          }
          idle_since = 0;
        } else if ((i & 1023u) == 0 && sent_all.load()) {
          // Everything sent and nothing more for 100 ms: the rest was lost.
          const rt::Nanos now = rt::monotonic_now();
          if (idle_since == 0) idle_since = now;
          if (now - idle_since > 100 * rt::kNanosPerMilli) break;
        }
      }
    });
  }
  std::thread sender([&] {
    fifo[receivers] = o.realtime && make_thread_realtime(o.priority);
    while (ready.load() < receivers) std::this_thread::yield();
    const rt::Nanos period = static_cast<rt::Nanos>(1e9 / c.rate_hz);
    rt::Nanos next = rt::monotonic_now() + 20 * rt::kNanosPerMilli;
    for (std::size_t i = 0; i < samples + kWarmup; ++i) {
      rt::monotonic_clock().sleep_until(next);
      next += period;
      send(static_cast<uint64_t>(i + 1));
    }
    sent_all = true;
  });
  sender.join();
  for (std::thread& t : threads) t.join();
  for (int r = 0; r < n; ++r) {
    result.latency.insert(result.latency.end(), per[r].begin(), per[r].end());
    result.lost += lost[r];
  }
  for (char f : fifo) result.fifo = result.fifo && f;
  return result;
}

struct TransportResult {
  FanResult fan;
  std::string error;
  std::string how;  // what was used, for the info
};

TransportResult run_iceoryx_case(const BusCase& c, std::size_t samples, bool busy, const BusOptions& o) {
  TransportResult out;
  const auto service = rt::service_for(("bench/" + c.name).c_str());
  iox::popo::PublisherOptions po;
  po.historyCapacity = 0;
  iox::popo::UntypedPublisher pub(service, po);
  iox::popo::SubscriberOptions so;
  so.queueCapacity = 4;
  so.historyRequest = 0;
  std::vector<std::unique_ptr<iox::popo::UntypedSubscriber>> subs;
  for (int r = 0; r < c.subscribers; ++r) subs.push_back(std::make_unique<iox::popo::UntypedSubscriber>(service, so));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  auto all_subscribed = [&] {
    for (auto& s : subs) {
      if (s->getSubscriptionState() != iox::SubscribeState::SUBSCRIBED) return false;
    }
    return true;
  };
  while (!all_subscribed() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!all_subscribed()) {
    out.error = "iceoryx " + c.name + ": the subscribers did not connect within 5 s";
    return out;
  }
  uint64_t loan_failures = 0;
  const auto bytes = static_cast<uint32_t>(c.bytes);
  auto send = [&](uint64_t seq) {
    auto loaned = pub.loan(bytes, alignof(PayloadHeader));
    if (loaned.has_error()) {
      ++loan_failures;
      return;
    }
    fill(static_cast<uint8_t*>(loaned.value()), c.bytes, seq);
    pub.publish(loaned.value());
  };
  // One WaitSet per receiver, made and attached on its thread.
  std::vector<std::unique_ptr<rt::WaitSet>> waitsets(c.subscribers);
  auto receive = [&](int r, PayloadHeader& h, bool busy) {
    if (busy) {
      auto taken = subs[r]->take();
      if (taken.has_error()) return false;
      h = header_of(taken.value());
      subs[r]->release(taken.value());
      return true;
    }
    if (!waitsets[r]) {
      waitsets[r] = std::make_unique<rt::WaitSet>();
      (void)waitsets[r]->iceoryx()->attachEvent(*subs[r], iox::popo::SubscriberEvent::DATA_RECEIVED);
    }
    auto taken = subs[r]->take();
    if (taken.has_error()) {
      waitsets[r]->timed_wait(100 * rt::kNanosPerMilli);
      taken = subs[r]->take();
      if (taken.has_error()) return false;
    }
    h = header_of(taken.value());
    subs[r]->release(taken.value());
    return true;
  };
  out.fan = run_fan(o, c, samples, busy, send, receive);
  for (auto& w : waitsets) w.reset();
  if (loan_failures != 0)
    out.error = "iceoryx " + c.name + ": " + std::to_string(loan_failures) + " loans failed (no chunk free)";
  out.how = "untyped publisher, payload written into the loaned chunk";
  subs.clear();
  return out;
}

// Busy receive into a payload that may come in pieces: adds the n bytes just read (n <= 0: none)
// to `partial`; true, with the header, once all `bytes` are in (and `partial` starts over).
bool gathered(ssize_t n, std::size_t& partial, std::size_t bytes, const uint8_t* payload, PayloadHeader& h) noexcept {
  if (n > 0) partial += static_cast<std::size_t>(n);
  if (partial < bytes) return false;
  partial = 0;
  h = header_of(payload);
  return true;
}

TransportResult run_uds_case(const BusCase& c, std::size_t samples, bool busy, const BusOptions& o) {
  TransportResult out;
  out.how = "socketpair(AF_UNIX, SOCK_STREAM) per subscriber, default buffers, sent to each in turn";
  std::vector<int> tx(c.subscribers, -1), rx(c.subscribers, -1);
  for (int r = 0; r < c.subscribers; ++r) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) {
      out.error = std::string("uds ") + c.name + ": socketpair: " + std::strerror(errno);
      for (int i = 0; i < r; ++i) {
        close(tx[i]);
        close(rx[i]);
      }
      return out;
    }
    tx[r] = sv[0];
    rx[r] = sv[1];
    timeval tv{0, 100'000};
    setsockopt(rx[r], SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  std::vector<uint8_t> outgoing(c.bytes);
  std::vector<std::vector<uint8_t>> incoming(c.subscribers, std::vector<uint8_t>(c.bytes));
  auto send = [&](uint64_t seq) {
    fill(outgoing.data(), c.bytes, seq);
    for (int fd : tx) send_all(fd, outgoing.data(), c.bytes);
  };
  std::vector<std::size_t> partial(c.subscribers, 0);  // busy: bytes of r's payload in so far
  auto receive = [&](int r, PayloadHeader& h, bool busy) {
    if (busy) {
      const ssize_t n = ::recv(rx[r], incoming[r].data() + partial[r], c.bytes - partial[r], MSG_DONTWAIT);
      return gathered(n, partial[r], c.bytes, incoming[r].data(), h);
    }
    std::size_t got = 0;
    while (got < c.bytes) {
      const ssize_t n = ::recv(rx[r], incoming[r].data() + got, c.bytes - got, MSG_WAITALL);
      if (n > 0) {
        got += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n == 0 || got == 0) return false;  // closed, or timed out between payloads
    }
    h = header_of(incoming[r].data());
    return true;
  };
  out.fan = run_fan(o, c, samples, busy, send, receive);
  for (int r = 0; r < c.subscribers; ++r) {
    close(tx[r]);
    close(rx[r]);
  }
  return out;
}

TransportResult run_mqueue_case(const BusCase& c, std::size_t samples, bool busy, const BusOptions& o) {
  TransportResult out;
  const long msgsize_max = mqueue_limit("msgsize_max");
  const long msg_max = mqueue_limit("msg_max");
  const std::size_t piece =
      msgsize_max > 0 ? std::min<std::size_t>(c.bytes, static_cast<std::size_t>(msgsize_max)) : c.bytes;
  const long depth = msg_max > 0 ? std::min<long>(msg_max, 10) : 8;
  out.how = "one queue per subscriber, " + std::to_string(depth) + " messages of " + std::to_string(piece) + " bytes" +
            (piece < c.bytes ? " (the payload split in " + std::to_string((c.bytes + piece - 1) / piece) + ")" : "");
  std::vector<mqd_t> queues, readers;  // the readers' descriptors are non-blocking when busy
  for (int r = 0; r < c.subscribers; ++r) {
    const std::string name = "/picopilot_bench_" + std::to_string(getpid()) + "_" + std::to_string(r);
    mq_attr attr{};
    attr.mq_maxmsg = depth;
    attr.mq_msgsize = static_cast<long>(piece);
    const mqd_t q = mq_open(name.c_str(), O_CREAT | O_EXCL | O_RDWR, 0600, &attr);
    if (q == static_cast<mqd_t>(-1)) {
      out.error = "mqueue " + c.name + ": mq_open (" + std::to_string(depth) + " messages of " + std::to_string(piece) +
                  " bytes): " + std::strerror(errno);
      for (mqd_t open : queues) mq_close(open);
      for (mqd_t open : readers) mq_close(open);
      return out;
    }
    const mqd_t reader = mq_open(name.c_str(), O_RDONLY | (busy ? O_NONBLOCK : 0));
    mq_unlink(name.c_str());  // gone with the descriptors
    queues.push_back(q);
    readers.push_back(reader == static_cast<mqd_t>(-1) ? q : reader);
  }
  std::vector<uint8_t> outgoing(c.bytes);
  std::vector<std::vector<uint8_t>> incoming(c.subscribers, std::vector<uint8_t>(c.bytes + piece));
  auto send = [&](uint64_t seq) {
    fill(outgoing.data(), c.bytes, seq);
    for (mqd_t q : queues) {
      for (std::size_t off = 0; off < c.bytes; off += piece) {
        mq_send(q, reinterpret_cast<const char*>(outgoing.data() + off), std::min(piece, c.bytes - off), 0);
      }
    }
  };
  std::vector<std::size_t> partial(c.subscribers, 0);
  auto receive = [&](int r, PayloadHeader& h, bool busy) {
    if (busy) {
      const ssize_t n =
          mq_receive(readers[r], reinterpret_cast<char*>(incoming[r].data() + partial[r]), piece, nullptr);
      return gathered(n, partial[r], c.bytes, incoming[r].data(), h);
    }
    std::size_t got = 0;
    while (got < c.bytes) {
      const timespec until = realtime_in(100'000'000);
      const ssize_t n =
          mq_timedreceive(readers[r], reinterpret_cast<char*>(incoming[r].data() + got), piece, nullptr, &until);
      if (n > 0) {
        got += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (got == 0) return false;
    }
    h = header_of(incoming[r].data());
    return true;
  };
  out.fan = run_fan(o, c, samples, busy, send, receive);
  for (std::size_t r = 0; r < queues.size(); ++r) {
    if (readers[r] != queues[r]) mq_close(readers[r]);
    mq_close(queues[r]);
  }
  return out;
}

}  // namespace

long mqueue_limit(const char* name) {
  long v = -1;
  std::ifstream in(std::string("/proc/sys/fs/mqueue/") + name);
  in >> v;
  return in ? v : -1;
}

const std::vector<BusCase>& bus_cases() {
  static const std::vector<BusCase> cases = {
      {"1KB", 1 * kKiB, 1, 1000, 1000},         {"4KB", 4 * kKiB, 1, 1000, 1000},
      {"64KB", 64 * kKiB, 1, 1000, 1000},       {"1MB", 1024 * kKiB, 1, 200, 500},
      {"4MB", 4096 * kKiB, 1, 50, 200},         {"fanout4_1MB", 1024 * kKiB, 4, 100, 300},
      {"fanout8_1MB", 1024 * kKiB, 8, 50, 200},
  };
  return cases;
}

const std::vector<rt::MemPool>& bench_mempools() {
  // Paced sending keeps one or two chunks in use per case; the counts leave room for the queues.
  static const std::vector<rt::MemPool> pools = {
      {64 * kKiB, 16},
      {1024 * kKiB, 16},
      {4096 * kKiB, 4},
  };
  return pools;
}

void run_bus_case(rt::Bus& bus, const BusCase& c, std::size_t samples, const BusOptions& o, const Progress& progress,
                  Section& s) {
  if (samples == 0) samples = c.samples;
  (void)source_bytes(c.bytes);  // made before the sender runs
  for (const bool busy : {true, false}) {
    const std::string name = busy ? c.name : c.name + "_blocking";
    if (progress) {
      progress("bus: " + name + ", " + std::to_string(c.subscribers) + " subscriber(s), " + std::to_string(samples) +
               " messages at " + std::to_string(static_cast<int>(c.rate_hz)) + " Hz per transport");
    }
    std::vector<std::pair<std::string, TransportResult>> runs;
    if (bus.mode() == rt::BusMode::embedded || c.bytes <= rt::bus_mempools().back().payload_bytes) {
      runs.emplace_back("iceoryx", run_iceoryx_case(c, samples, busy, o));
      bus.settle();
    } else {
      s.notes.push_back("iceoryx " + name +
                        ": not run on an external RouDi (config/roudi.toml has no pool this large)");
    }
    if (o.uds) runs.emplace_back("uds", run_uds_case(c, samples, busy, o));
    if (o.mqueue) runs.emplace_back("mqueue", run_mqueue_case(c, samples, busy, o));

    nlohmann::json info = {
        {"bytes", c.bytes},
        {"subscribers", c.subscribers},
        {"rate_hz", c.rate_hz},
        {"messages", samples},
        {"warmup", kWarmup},
        {"receive", busy ? "one thread polling every subscriber (busy)" : "a thread per subscriber, blocking"}};
    const std::size_t first = s.series.size();
    for (auto& [t, r] : runs) {
      const std::string key = t + "_" + name;
      std::string label = (t == "uds" ? std::string("UDS") : t) + ", " + c.name + (busy ? ", busy poll" : ", blocking");
      if (c.subscribers > 1) label += ", every delivery";
      info[t] = {{"how", r.how}, {"lost", r.fan.lost}, {"fifo", r.fan.fifo}};
      if (!r.error.empty()) s.notes.push_back(r.error);
      if (r.fan.lost != 0) s.notes.push_back(key + ": " + std::to_string(r.fan.lost) + " messages lost");
      if (o.realtime && !r.fan.fifo) s.notes.push_back(key + ": SCHED_FIFO refused, SCHED_OTHER");
      s.series.push_back(make_series(key, label, std::move(r.fan.latency)));
    }
    const Series* ice = nullptr;
    for (std::size_t i = first; i < s.series.size(); ++i) {
      if (s.series[i].key == "iceoryx_" + name) ice = &s.series[i];
    }
    for (std::size_t i = first; ice != nullptr && i < s.series.size(); ++i) {
      const Series& other = s.series[i];
      if (&other == ice || other.summary.n == 0 || ice->summary.n == 0) continue;
      const std::string t = other.key.substr(0, other.key.find('_'));
      s.ratios.push_back(
          ratio(t + "_over_iceoryx_" + name, (t == "uds" ? "UDS" : t) + " / iceoryx, " + name, other, *ice));
    }
    s.info["cases"][name] = info;
  }
}

}  // namespace pp::bench
