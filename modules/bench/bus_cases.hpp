// The bus benchmark's cases where the transports differ, beside the 4 KB LaserScan: a payload sweep
// (1 kB to 4 MB, one subscriber) and a fan-out of one 1 MB publisher to 4 and 8 subscribers. Each
// case runs iceoryx (the payload written into the loaned chunk: zero copy), a Unix domain socket
// (SOCK_STREAM, one socket per subscriber: a datagram cannot hold megabytes) and a POSIX message
// queue (one per subscriber; payloads split into messages of fs.mqueue.msgsize_max bytes) one after
// the other, paced: first with one thread busy polling every subscriber (the transport's own cost,
// no wake-up in the path; series <transport>_<case>), then with a blocking thread per subscriber
// (<transport>_<case>_blocking: what a woken reader sees, mostly the wake-up on this machine). The
// sender copies the payload from its source into the outgoing buffer (or chunk) and stamps it
// last; the receiver records now - stamp once the whole payload is in (every subscriber's delivery
// is one sample).
#pragma once

#include <time.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bus_latency.hpp"
#include "bench/section.hpp"
#include "rt/bus.hpp"

namespace pp::bench {

struct BusCase {
  std::string name;     // JSON suffix: iceoryx_<name>, uds_over_iceoryx_<name>
  std::size_t bytes;    // payload
  int subscribers;      // receivers, each its own thread (and socket, queue)
  double rate_hz;       // sending rate: slow enough for the slowest transport
  std::size_t samples;  // messages by default (each delivered to every subscriber)
};

// 1KB, 4KB, 64KB, 1MB, 4MB, fanout4_1MB, fanout8_1MB.
const std::vector<BusCase>& bus_cases();

// The pools the cases need beyond rt::bus_mempools(), for the benchmark's own embedded RouDi only
// (rt::Bus::start's extra_pools): about 33 MB of shared memory while `picopilot-bench bus` runs.
const std::vector<rt::MemPool>& bench_mempools();

// Runs one case for the three transports, busy then blocking (samples: messages; 0: the case's
// default) and adds its series (<transport>_<case>, <transport>_<case>_blocking), ratios
// (<transport>_over_iceoryx_<case>[_blocking]), notes and info to s.
void run_bus_case(rt::Bus& bus, const BusCase& c, std::size_t samples, const BusOptions& options,
                  const Progress& progress, Section& s);

// fs.mqueue.msgsize_max and msg_max (-1 if unreadable).
long mqueue_limit(const char* name);

// CLOCK_REALTIME now + nanoseconds: mq_timedreceive's absolute timeout.
timespec realtime_in(long nanoseconds);

// Writes all `bytes` to the stream socket `fd` (retrying on EINTR); false if it closed or failed.
bool send_all(int fd, const uint8_t* data, std::size_t bytes) noexcept;

}  // namespace pp::bench
