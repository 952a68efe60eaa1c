// Both sides of the ping-pong: this process's timing loop and the peer's echo loop, per transport.
// Busy loops look at the clock every few thousand polls so a dead peer ends them (they may run
// at SCHED_FIFO).
#include "bench/bus_pingpong.hpp"

#include <fcntl.h>
#include <mqueue.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include "bench/bus_cases.hpp"
#include "bench/realtime.hpp"
#include "iceoryx_posh/popo/untyped_publisher.hpp"
#include "rt/clock.hpp"

extern char** environ;

namespace pp::bench {

namespace {

constexpr std::size_t kBytes = 4096;
constexpr std::size_t kWarmup = 100;
constexpr rt::Nanos kGiveUp = 3 * rt::kNanosPerSecond;  // no echo (or ping) this long: the other side is gone
constexpr const char* kPing = "bench/ping";
constexpr const char* kPong = "bench/pong";

// One end of the iceoryx ping-pong: it publishes on one topic and listens on the other (no
// history, a short queue), the same on the measuring side and in the peer.
struct IceoryxEnd {
  IceoryxEnd(const char* out_topic, const char* in_topic)
      : out(rt::service_for(out_topic), publisher_options()), in(rt::service_for(in_topic), subscriber_options()) {}
  static iox::popo::PublisherOptions publisher_options() {
    iox::popo::PublisherOptions po;
    po.historyCapacity = 0;
    return po;
  }
  static iox::popo::SubscriberOptions subscriber_options() {
    iox::popo::SubscriberOptions so;
    so.queueCapacity = 4;
    so.historyRequest = 0;
    return so;
  }
  iox::popo::UntypedPublisher out;
  iox::popo::UntypedSubscriber in;
};

enum class Mode { busy, blocking };

// Calls done() (true when the message is in) until it holds or kGiveUp passed: busy, it spins
// and looks at the clock every 4096 polls; blocking, done() blocks itself (up to 100 ms a call).
template <typename F>
bool until_done(Mode mode, F&& done) noexcept {
  const rt::Nanos limit = rt::monotonic_now() + kGiveUp;
  const uint32_t mask = mode == Mode::busy ? 4095u : 0u;
  for (uint32_t i = 1;; ++i) {
    if (done()) return true;
    if ((i & mask) == 0 && rt::monotonic_now() > limit) return false;
  }
}

// A whole payload from a stream socket: busy (MSG_DONTWAIT polls) or blocking (SO_RCVTIMEO 100 ms).
bool recv_whole(int fd, uint8_t* buf, std::size_t bytes, Mode mode) noexcept {
  std::size_t got = 0;
  return until_done(mode, [&] {
    const ssize_t n = ::recv(fd, buf + got, bytes - got, mode == Mode::busy ? MSG_DONTWAIT : MSG_WAITALL);
    if (n > 0) got += static_cast<std::size_t>(n);
    return got == bytes;
  });
}

// A whole payload from a queue (messages of `piece` bytes): busy (O_NONBLOCK) or blocking (100 ms).
bool mq_whole(mqd_t q, uint8_t* buf, std::size_t bytes, std::size_t piece, Mode mode) noexcept {
  std::size_t got = 0;
  return until_done(mode, [&] {
    ssize_t n;
    if (mode == Mode::busy) {
      n = mq_receive(q, reinterpret_cast<char*>(buf + got), piece, nullptr);
    } else {
      const timespec until = realtime_in(100'000'000);
      n = mq_timedreceive(q, reinterpret_cast<char*>(buf + got), piece, nullptr, &until);
    }
    if (n > 0) got += static_cast<std::size_t>(n);
    return got >= bytes;
  });
}

void mq_whole_send(mqd_t q, const uint8_t* buf, std::size_t bytes, std::size_t piece) noexcept {
  for (std::size_t off = 0; off < bytes; off += piece) {
    mq_send(q, reinterpret_cast<const char*>(buf + off), std::min(piece, bytes - off), 0);
  }
}

std::size_t mq_piece() {
  const long max = mqueue_limit("msgsize_max");
  return max > 0 ? std::min<std::size_t>(kBytes, static_cast<std::size_t>(max)) : kBytes;
}

// An iceoryx sample from `sub`: busy (take until one comes) or blocking (its WaitSet).
const void* take_sample(iox::popo::UntypedSubscriber& sub, rt::WaitSet* ws, Mode mode) noexcept {
  const void* got = nullptr;
  until_done(mode, [&] {
    auto t = sub.take();
    if (!t.has_error()) {
      got = t.value();
      return true;
    }
    if (mode == Mode::blocking) ws->timed_wait(100 * rt::kNanosPerMilli);
    return false;
  });
  return got;
}

void stamp(uint8_t* payload, uint64_t seq) noexcept { std::memcpy(payload + sizeof(rt::Nanos), &seq, sizeof seq); }

std::string own_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("picopilot-bench") : p.string();
}

pid_t spawn_peer(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) pid = -1;
  return pid;
}

// The peer is done (or is ended after a grace period).
int reap(pid_t pid) {
  for (int i = 0; i < 300; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return -1;
}

struct LoopResult {
  std::vector<double> one_way;  // us, half of each round trip
  bool fifo = false;
  bool complete = true;
};

// Runs the timing loop on a thread of its own (SCHED_FIFO when asked): round_trip(seq) sends and
// waits for the echo, false if none came.
template <typename RoundTrip>
LoopResult timing_loop(std::size_t n, const BusOptions& o, RoundTrip&& round_trip) {
  LoopResult r;
  r.one_way.reserve(n);
  std::thread t([&] {
    r.fifo = o.realtime && make_thread_realtime(o.priority);
    for (std::size_t i = 0; i < n + kWarmup; ++i) {
      rt::Nanos sent = 0;
      if (!round_trip(static_cast<uint64_t>(i + 1), sent)) {
        r.complete = false;
        return;
      }
      const rt::Nanos back = rt::monotonic_now();
      if (i >= kWarmup) r.one_way.push_back(rt::to_micros(back - sent) / 2.0);
    }
  });
  t.join();
  return r;
}

struct Measured {
  LoopResult loop;
  std::string error;
  int peer_status = 0;
};

Measured pingpong_iceoryx(rt::Bus& bus, Mode mode, std::size_t n, const BusOptions& o) {
  Measured m;
  IceoryxEnd end(kPing, kPong);
  iox::popo::UntypedPublisher& ping = end.out;
  iox::popo::UntypedSubscriber& pong = end.in;
  const pid_t peer = spawn_peer({own_executable(), "peer", "iceoryx", mode == Mode::busy ? "busy" : "blocking",
                                 std::to_string(kBytes), std::to_string(n + kWarmup)});
  if (peer < 0) {
    m.error = "iceoryx ping-pong: could not start picopilot-bench peer";
    return m;
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((!ping.hasSubscribers() || pong.getSubscriptionState() != iox::SubscribeState::SUBSCRIBED) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!ping.hasSubscribers() || pong.getSubscriptionState() != iox::SubscribeState::SUBSCRIBED) {
    m.error = "iceoryx ping-pong: the peer did not connect within 10 s";
    ::kill(peer, SIGKILL);
    reap(peer);
    return m;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the peer enters its loop
  rt::WaitSet ws;
  (void)ws.iceoryx()->attachEvent(pong, iox::popo::SubscriberEvent::DATA_RECEIVED);
  const std::vector<uint8_t>& src = [] {
    static std::vector<uint8_t> v(kBytes, 0x5a);
    return v;
  }();
  m.loop = timing_loop(n, o, [&](uint64_t seq, rt::Nanos& sent) {
    auto loaned = ping.loan(static_cast<uint32_t>(kBytes), 8);
    if (loaned.has_error()) return false;
    auto* p = static_cast<uint8_t*>(loaned.value());
    std::memcpy(p, src.data(), kBytes);
    stamp(p, seq);
    sent = rt::monotonic_now();
    ping.publish(loaned.value());
    const void* back = take_sample(pong, &ws, mode);
    if (back == nullptr) return false;
    pong.release(back);
    return true;
  });
  ws.iceoryx()->detachEvent(pong, iox::popo::SubscriberEvent::DATA_RECEIVED);
  m.peer_status = reap(peer);
  bus.settle();
  return m;
}

Measured pingpong_uds(Mode mode, std::size_t n, const BusOptions& o) {
  Measured m;
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) {
    m.error = std::string("uds ping-pong: socketpair: ") + std::strerror(errno);
    return m;
  }
  fcntl(sv[0], F_SETFD, FD_CLOEXEC);  // the peer keeps only its end
  timeval tv{0, 100'000};
  setsockopt(sv[0], SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  const pid_t peer = spawn_peer({own_executable(), "peer", "uds", mode == Mode::busy ? "busy" : "blocking",
                                 std::to_string(kBytes), std::to_string(n + kWarmup), std::to_string(sv[1])});
  close(sv[1]);
  if (peer < 0) {
    close(sv[0]);
    m.error = "uds ping-pong: could not start picopilot-bench peer";
    return m;
  }
  std::vector<uint8_t> out(kBytes, 0x5a), in(kBytes);
  m.loop = timing_loop(n, o, [&](uint64_t seq, rt::Nanos& sent) {
    std::memset(out.data(), 0x5a, kBytes);
    stamp(out.data(), seq);
    sent = rt::monotonic_now();
    return send_all(sv[0], out.data(), kBytes) && recv_whole(sv[0], in.data(), kBytes, mode);
  });
  close(sv[0]);
  m.peer_status = reap(peer);
  return m;
}

Measured pingpong_mqueue(Mode mode, std::size_t n, const BusOptions& o) {
  Measured m;
  const std::size_t piece = mq_piece();
  const std::string base = "/picopilot_pingpong_" + std::to_string(getpid());
  const std::string names[2] = {base + "_ping", base + "_pong"};
  mqd_t q[2];
  for (int i = 0; i < 2; ++i) {
    mq_attr attr{};
    attr.mq_maxmsg = 8;
    attr.mq_msgsize = static_cast<long>(piece);
    // This side sends pings (blocking) and receives pongs (busy: non-blocking).
    const int flags = O_CREAT | O_EXCL | O_RDWR | (i == 1 && mode == Mode::busy ? O_NONBLOCK : 0);
    q[i] = mq_open(names[i].c_str(), flags, 0600, &attr);
    if (q[i] == static_cast<mqd_t>(-1)) {
      m.error = "mqueue ping-pong: mq_open: " + std::string(std::strerror(errno));
      if (i == 1) {
        mq_close(q[0]);
        mq_unlink(names[0].c_str());
      }
      return m;
    }
  }
  const pid_t peer = spawn_peer({own_executable(), "peer", "mqueue", mode == Mode::busy ? "busy" : "blocking",
                                 std::to_string(kBytes), std::to_string(n + kWarmup), names[0], names[1]});
  if (peer >= 0) {
    std::vector<uint8_t> out(kBytes, 0x5a), in(kBytes + piece);
    m.loop = timing_loop(n, o, [&](uint64_t seq, rt::Nanos& sent) {
      std::memset(out.data(), 0x5a, kBytes);
      stamp(out.data(), seq);
      sent = rt::monotonic_now();
      mq_whole_send(q[0], out.data(), kBytes, piece);
      return mq_whole(q[1], in.data(), kBytes, piece, mode);
    });
    m.peer_status = reap(peer);
  } else {
    m.error = "mqueue ping-pong: could not start picopilot-bench peer";
  }
  for (int i = 0; i < 2; ++i) {
    mq_close(q[i]);
    mq_unlink(names[i].c_str());
  }
  return m;
}

// The peer's echo loops.
int peer_iceoryx(Mode mode, std::size_t bytes, std::size_t count) {
  auto bus = rt::Bus::start(rt::BusMode::external, "picopilot_bench_peer");
  if (!bus) {
    std::fprintf(stderr, "picopilot-bench peer: %s\n", bus.error().c_str());
    return 3;
  }
  IceoryxEnd end(kPong, kPing);
  iox::popo::UntypedPublisher& pong = end.out;
  iox::popo::UntypedSubscriber& ping = end.in;
  rt::WaitSet ws;
  (void)ws.iceoryx()->attachEvent(ping, iox::popo::SubscriberEvent::DATA_RECEIVED);
  int status = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const void* in = take_sample(ping, &ws, mode);
    if (in == nullptr) {
      status = 3;
      break;
    }
    auto loaned = pong.loan(static_cast<uint32_t>(bytes), 8);
    if (!loaned.has_error()) {
      std::memcpy(loaned.value(), in, bytes);
      pong.publish(loaned.value());
    }
    ping.release(in);
  }
  ws.iceoryx()->detachEvent(ping, iox::popo::SubscriberEvent::DATA_RECEIVED);
  return status;
}

int peer_uds(Mode mode, std::size_t bytes, std::size_t count, int fd) {
  timeval tv{0, 100'000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::vector<uint8_t> buf(bytes);
  for (std::size_t i = 0; i < count; ++i) {
    if (!recv_whole(fd, buf.data(), bytes, mode) || !send_all(fd, buf.data(), bytes)) return 3;
  }
  close(fd);
  return 0;
}

int peer_mqueue(Mode mode, std::size_t bytes, std::size_t count, const std::string& ping_name,
                const std::string& pong_name) {
  const mqd_t ping = mq_open(ping_name.c_str(), O_RDONLY | (mode == Mode::busy ? O_NONBLOCK : 0));
  const mqd_t pong = mq_open(pong_name.c_str(), O_WRONLY);
  if (ping == static_cast<mqd_t>(-1) || pong == static_cast<mqd_t>(-1)) return 3;
  mq_attr attr{};
  mq_getattr(ping, &attr);
  const auto piece = static_cast<std::size_t>(attr.mq_msgsize);
  std::vector<uint8_t> buf(bytes + piece);
  int status = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!mq_whole(ping, buf.data(), bytes, piece, mode)) {
      status = 3;
      break;
    }
    mq_whole_send(pong, buf.data(), bytes, piece);
  }
  mq_close(ping);
  mq_close(pong);
  return status;
}

}  // namespace

int run_pingpong_peer(const std::vector<std::string>& a) {
  if (a.size() < 4 || (a[1] != "busy" && a[1] != "blocking")) return 2;
  const Mode mode = a[1] == "busy" ? Mode::busy : Mode::blocking;
  const std::size_t bytes = std::stoul(a[2]);
  const std::size_t count = std::stoul(a[3]);
  if (bytes < 16 || bytes > 64 * 1024) return 2;
  make_thread_realtime(80);  // as the timing side (refused: SCHED_OTHER, both say nothing more)
  if (a[0] == "iceoryx") return peer_iceoryx(mode, bytes, count);
  if (a[0] == "uds" && a.size() == 5) return peer_uds(mode, bytes, count, std::stoi(a[4]));
  if (a[0] == "mqueue" && a.size() == 6) return peer_mqueue(mode, bytes, count, a[4], a[5]);
  return 2;
}

void run_pingpong(rt::Bus& bus, std::size_t round_trips, const BusOptions& o, const Progress& progress, Section& s) {
  for (Mode mode : {Mode::busy, Mode::blocking}) {
    const std::string name = mode == Mode::busy ? "pingpong_4KB" : "pingpong_4KB_blocking";
    const std::size_t n = round_trips != 0 ? round_trips : (mode == Mode::busy ? 10000 : 2000);
    if (progress) progress("bus: " + name + ", " + std::to_string(n) + " round trips per transport");
    std::vector<std::pair<std::string, Measured>> runs;
    runs.emplace_back("iceoryx", pingpong_iceoryx(bus, mode, n, o));
    if (o.uds) runs.emplace_back("uds", pingpong_uds(mode, n, o));
    if (o.mqueue) runs.emplace_back("mqueue", pingpong_mqueue(mode, n, o));
    nlohmann::json info = {{"bytes", kBytes},
                           {"round_trips", n},
                           {"warmup", kWarmup},
                           {"polling", mode == Mode::busy ? "busy on both sides" : "blocking on both sides"}};
    const std::size_t first = s.series.size();
    for (auto& [t, m] : runs) {
      const std::string key = t + "_" + name;
      info[t] = {{"fifo", m.loop.fifo}, {"complete", m.loop.complete}, {"peer_status", m.peer_status}};
      if (!m.error.empty()) s.notes.push_back(m.error);
      if (m.error.empty() && (!m.loop.complete || m.peer_status != 0)) {
        s.notes.push_back(key + ": the echo stopped coming (peer status " + std::to_string(m.peer_status) + ")");
      }
      const std::string label =
          (t == "uds" ? std::string("UDS") : t) + ", " + name + " between processes (one way: RTT/2)";
      s.series.push_back(make_series(key, label, std::move(m.loop.one_way)));
    }
    const Series* ice = &s.series[first];
    for (std::size_t i = first + 1; i < s.series.size(); ++i) {
      const Series& other = s.series[i];
      if (other.summary.n == 0 || ice->summary.n == 0) continue;
      const std::string t = other.key.substr(0, other.key.find('_'));
      s.ratios.push_back(
          ratio(t + "_over_iceoryx_" + name, (t == "uds" ? "UDS" : t) + " / iceoryx, " + name, other, *ice));
    }
    s.info["cases"][name] = info;
  }
}

}  // namespace pp::bench
