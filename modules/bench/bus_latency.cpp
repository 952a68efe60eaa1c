// The paced sender/receiver pair shared by the three transports; each transport adds only its
// send and its blocking receive.
#include "bench/bus_latency.hpp"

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
#include <thread>
#include <vector>

#include "bench/bus_cases.hpp"
#include "bench/bus_pingpong.hpp"
#include "bench/realtime.hpp"
#include "msgs/laser_scan.hpp"
#include "rt/clock.hpp"

namespace pp::bench {

namespace {

constexpr std::size_t kWarmup = 16;
constexpr msgs::Topic<msgs::LaserScan> kBenchTopic{"bench/scan"};

// What a driver would have: a full scan to copy into the outgoing message.
const msgs::LaserScan& source_scan() {
  static const msgs::LaserScan scan = [] {
    msgs::LaserScan s;
    s.count = msgs::LaserScan::kMaxBeams;
    for (uint32_t i = 0; i < s.count; ++i) s.ranges[i] = 1.0f + 0.001f * static_cast<float>(i);
    return s;
  }();
  return scan;
}

// What every transport sends: the source scan's beams, copied into the outgoing message (the copy
// is part of each one's cost), stamped last, just before it goes.
void fill_outgoing(msgs::LaserScan& out) noexcept {
  const msgs::LaserScan& src = source_scan();
  out.count = src.count;
  std::memcpy(out.ranges, src.ranges, sizeof src.ranges);
  out.header.stamp_ns = rt::monotonic_now();
}

// Sends samples + kWarmup messages at the rate; the receiver keeps the latencies after the
// warm-up. send(seq) stamps and sends one message; poll(on) waits up to 100 ms and calls
// on(stamp, seq, arrival) for each message that arrived.
template <typename Send, typename Poll>
TransportRun run_paced(const BusOptions& o, const std::string& key, const std::string& label, Send&& send, Poll&& poll,
                       const Progress& progress) {
  TransportRun run;
  std::vector<double> latency;
  latency.reserve(o.samples);
  std::atomic<bool> ready{false}, sent_all{false};
  std::atomic<std::size_t> received{0};
  uint64_t last_seq = 0, lost = 0;
  if (o.realtime) lock_memory();

  std::thread receiver([&] {
    run.receiver_fifo = o.realtime && make_thread_realtime(o.priority + 1);
    ready = true;
    std::size_t n = 0;
    bool idle_after_end = false;
    while (latency.size() < o.samples && !idle_after_end) {
      const bool ended = sent_all.load();
      const std::size_t got = poll([&](rt::Nanos stamp, uint64_t seq, rt::Nanos arrival) {
        if (last_seq != 0 && seq > last_seq + 1) lost += seq - last_seq - 1;
        last_seq = seq;
        if (++n > kWarmup && latency.size() < o.samples) latency.push_back(rt::to_micros(arrival - stamp));
      });
      received.store(latency.size(), std::memory_order_relaxed);
      idle_after_end = ended && got == 0;
    }
  });
  std::thread sender([&] {
    run.sender_fifo = o.realtime && make_thread_realtime(o.priority);
    while (!ready.load()) std::this_thread::yield();
    const rt::Nanos period = static_cast<rt::Nanos>(1e9 / o.rate_hz);
    rt::Nanos next = rt::monotonic_now() + 10 * period;
    for (std::size_t i = 0; i < o.samples + kWarmup; ++i) {
      rt::monotonic_clock().sleep_until(next);
      next += period;
      send(static_cast<uint64_t>(i + 1));
    }
    sent_all = true;
  });
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  while (!sent_all.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = std::chrono::steady_clock::now();
    if (progress && now - last >= std::chrono::seconds(2)) {
      last = now;
      progress("bus: " + key + " " + std::to_string(received.load()) + "/" + std::to_string(o.samples));
    }
  }
  sender.join();
  receiver.join();
  run.lost = lost;
  run.latency = make_series(key, label, std::move(latency));
  return run;
}

}  // namespace

std::size_t scan_bytes() noexcept { return sizeof(msgs::LaserScan); }

TransportRun run_iceoryx(rt::Bus& bus, const BusOptions& o, const Progress& progress) {
  rt::Publisher<msgs::LaserScan> pub(bus, kBenchTopic);
  rt::Subscriber<msgs::LaserScan> sub(bus, kBenchTopic, rt::QueueKind::queued, 256);
  const std::string label = o.in_place ? "iceoryx, filled in place (zero copy)" : "iceoryx, publish a copy";
  if (!rt::wait_subscribed({&sub}, 5000)) {
    TransportRun run;
    run.error = "iceoryx: the subscriber did not connect within 5 s";
    run.latency = make_series("iceoryx", label, {});
    return run;
  }
  rt::WaitSet ws;  // attached from the receiver thread's first poll
  bool attached = false;
  msgs::LaserScan copy = source_scan();
  auto send = [&](uint64_t) {
    if (o.in_place) {
      pub.publish_in_place([](msgs::LaserScan& s) { fill_outgoing(s); });
    } else {
      copy.header.stamp_ns = rt::monotonic_now();
      pub.publish(copy);
    }
  };
  auto poll = [&](auto&& on) -> std::size_t {
    if (!attached) attached = sub.attach(ws);
    ws.timed_wait(100 * rt::kNanosPerMilli);
    return sub.drain([&](const msgs::LaserScan& s) { on(s.header.stamp_ns, s.header.seq, rt::monotonic_now()); });
  };
  TransportRun run = run_paced(o, "iceoryx", label, send, poll, progress);
  run.lost = sub.missed();
  return run;
}

TransportRun run_uds(const BusOptions& o, const Progress& progress) {
  const std::string label = "Unix domain socket (SOCK_SEQPACKET)";
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv) != 0) {
    TransportRun run;
    run.error = std::string("uds: socketpair: ") + std::strerror(errno);
    run.latency = make_series("uds", label, {});
    return run;
  }
  timeval tv{0, 100'000};
  setsockopt(sv[1], SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  msgs::LaserScan out{}, in{};
  auto send = [&](uint64_t seq) {
    out.header.seq = seq;
    fill_outgoing(out);
    (void)!::send(sv[0], &out, sizeof out, 0);
  };
  auto poll = [&](auto&& on) -> std::size_t {
    const ssize_t n = ::recv(sv[1], &in, sizeof in, 0);
    if (n != static_cast<ssize_t>(sizeof in)) return 0;
    on(in.header.stamp_ns, in.header.seq, rt::monotonic_now());
    return 1;
  };
  TransportRun run = run_paced(o, "uds", label, send, poll, progress);
  close(sv[0]);
  close(sv[1]);
  return run;
}

TransportRun run_mqueue(const BusOptions& o, const Progress& progress) {
  const std::string label = "POSIX message queue";
  const std::string name = "/picopilot_bench_" + std::to_string(getpid());
  mq_attr attr{};
  attr.mq_maxmsg = 8;
  attr.mq_msgsize = static_cast<long>(sizeof(msgs::LaserScan));
  const mqd_t q = mq_open(name.c_str(), O_CREAT | O_EXCL | O_RDWR, 0600, &attr);
  if (q == static_cast<mqd_t>(-1)) {
    TransportRun run;
    run.error = std::string("mqueue: mq_open (message size ") + std::to_string(sizeof(msgs::LaserScan)) +
                " bytes, 8 messages): " + std::strerror(errno);
    run.latency = make_series("mqueue", label, {});
    return run;
  }
  mq_unlink(name.c_str());  // gone with the descriptor
  msgs::LaserScan out{}, in{};
  auto send = [&](uint64_t seq) {
    out.header.seq = seq;
    fill_outgoing(out);
    mq_send(q, reinterpret_cast<const char*>(&out), sizeof out, 0);
  };
  auto poll = [&](auto&& on) -> std::size_t {
    const timespec until = realtime_in(100'000'000);
    const ssize_t n = mq_timedreceive(q, reinterpret_cast<char*>(&in), sizeof in, nullptr, &until);
    if (n != static_cast<ssize_t>(sizeof in)) return 0;
    on(in.header.stamp_ns, in.header.seq, rt::monotonic_now());
    return 1;
  };
  TransportRun run = run_paced(o, "mqueue", label, send, poll, progress);
  mq_close(q);
  return run;
}

// Long on purpose, as every benchmark runner here: the three transports measured and reported in
// the order they run, so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
Section run_bus(rt::Bus& bus, const BusOptions& o, const Progress& progress) {
  Section s;
  s.name = "bus";
  s.same_axis = true;
  char title[200];
  std::snprintf(title, sizeof title, "bus: one-way latency of a %zu-byte LaserScan between two threads, %g Hz",
                scan_bytes(), o.rate_hz);
  s.title = title;
  long msgsize_max = -1;
  {
    std::ifstream in("/proc/sys/fs/mqueue/msgsize_max");
    in >> msgsize_max;
  }
  s.info = {{"bytes", scan_bytes()},
            {"rate_hz", o.rate_hz},
            {"samples", o.samples},
            {"warmup", kWarmup},
            {"iceoryx_publish", o.in_place ? "in_place" : "copy"},
            {"mqueue_msgsize_max", msgsize_max},
            {"mqueue_msgsize_enough", msgsize_max < 0 || static_cast<std::size_t>(msgsize_max) >= scan_bytes()},
            {"bus", rt::to_string(bus.mode())}};

  // Rounds, each transport in turn, so a change in the machine's load (it may be shared) falls on
  // all three alike rather than on whichever ran during it.
  const std::size_t rounds = o.samples >= 1000 ? 5 : 1;
  s.info["rounds"] = rounds;
  s.info["order"] = "rounds of iceoryx, uds, mqueue in turn";
  std::vector<TransportRun> runs;
  std::vector<std::vector<double>> samples;
  std::size_t done = 0;
  for (std::size_t r = 0; r < rounds; ++r) {
    BusOptions chunk = o;
    chunk.samples = (o.samples - done) / (rounds - r);
    done += chunk.samples;
    if (progress)
      progress("bus: round " + std::to_string(r + 1) + "/" + std::to_string(rounds) + ", " +
               std::to_string(chunk.samples) + " samples per transport");
    std::vector<TransportRun> round;
    round.push_back(run_iceoryx(bus, chunk, progress));
    if (o.uds) round.push_back(run_uds(chunk, progress));
    if (o.mqueue) round.push_back(run_mqueue(chunk, progress));
    for (std::size_t t = 0; t < round.size(); ++t) {
      if (r == 0) {
        runs.push_back(std::move(round[t]));
        samples.push_back(std::move(runs[t].latency.samples));
        continue;
      }
      TransportRun& acc = runs[t];
      const std::vector<double>& more = round[t].latency.samples;
      samples[t].insert(samples[t].end(), more.begin(), more.end());
      acc.lost += round[t].lost;
      acc.sender_fifo = acc.sender_fifo && round[t].sender_fifo;
      acc.receiver_fifo = acc.receiver_fifo && round[t].receiver_fifo;
      if (acc.error.empty()) acc.error = round[t].error;
    }
  }
  for (std::size_t t = 0; t < runs.size(); ++t) {
    runs[t].latency = make_series(runs[t].latency.key, runs[t].latency.label, std::move(samples[t]));
  }
  if (o.mqueue && msgsize_max >= 0 && static_cast<std::size_t>(msgsize_max) < scan_bytes()) {
    s.notes.push_back("fs.mqueue.msgsize_max is " + std::to_string(msgsize_max) + " bytes, less than the " +
                      std::to_string(scan_bytes()) +
                      "-byte scan: an unprivileged mq_open fails (raise it: sysctl -w fs.mqueue.msgsize_max=8192)");
  }
  bool all_fifo = true;
  nlohmann::json lost = nlohmann::json::object();
  for (TransportRun& r : runs) {
    all_fifo = all_fifo && r.sender_fifo && r.receiver_fifo;
    if (!r.error.empty()) s.notes.push_back(r.error);
    lost[r.latency.key] = r.lost;
    if (r.lost != 0) s.notes.push_back(r.latency.key + ": " + std::to_string(r.lost) + " messages lost");
    s.series.push_back(std::move(r.latency));
  }
  s.info["lost"] = lost;
  const std::string sched = sched_text(o.realtime, all_fifo, o.priority);
  s.info["scheduling"] = sched;
  s.info["sender_priority"] = o.priority;
  s.info["receiver_priority"] = o.priority + 1;
  s.title += ", " + sched;
  if (o.realtime && !all_fifo) s.notes.push_back("SCHED_FIFO was refused: the threads fell back to SCHED_OTHER");
  const Series& ice = s.series.front();
  for (std::size_t i = 1; i < s.series.size(); ++i) {
    if (s.series[i].summary.n == 0 || ice.summary.n == 0) continue;
    const std::string k = s.series[i].key;
    s.ratios.push_back(
        ratio(k + "_over_iceoryx", (k == "uds" ? "UDS" : k) + " / iceoryx (p50, p99)", s.series[i], ice));
  }
  if (o.cases) {
    for (const BusCase& c : bus_cases()) run_bus_case(bus, c, o.case_samples, o, progress, s);
  }
  if (o.pingpong) run_pingpong(bus, o.case_samples, o, progress, s);
  if (o.cases || o.pingpong) {
    s.title = "bus: one-way latency, a " + std::to_string(scan_bytes()) +
              "-byte LaserScan, payloads 1 kB to 4 MB, fan-out to 4 and 8, ping-pong between processes, " + sched;
    s.notes.push_back(
        "cases: the Unix socket is SOCK_STREAM (default buffers; a datagram cannot hold 1 MB), the "
        "queue's messages are at most fs.mqueue.msgsize_max (" +
        std::to_string(msgsize_max) + ") bytes, larger payloads split into such messages");
  }
  return s;
}

}  // namespace pp::bench
