// One-way latency of a LaserScan between two threads of one process, through iceoryx (the
// project's bus, rt/bus.hpp) and, for comparison in the same run, through a Unix domain socket
// (SOCK_SEQPACKET) and a POSIX message queue carrying the same bytes. The sender stamps
// CLOCK_MONOTONIC just before sending; the receiver, blocked until the message arrives, records
// now - stamp. Same rate, same priorities, one transport after the other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "bench/section.hpp"
#include "rt/bus.hpp"

namespace pp::bench {

struct BusOptions {
  std::size_t samples = 5000;  // per transport, after 16 warm-up messages
  double rate_hz = 1000.0;
  bool in_place = true;  // iceoryx: fill the loaned chunk (zero copy); false: publish a copy
  bool realtime = true;  // SCHED_FIFO: sender `priority`, receiver `priority` + 1
  int priority = 80;
  bool uds = true;
  bool mqueue = true;
  // The cases where the transports differ (bus_cases.hpp, bus_pingpong.hpp), after the scan.
  bool cases = true;
  bool pingpong = true;
  std::size_t case_samples = 0;  // messages (round trips) per case; 0: each case's default
};

struct TransportRun {
  Series latency;
  uint64_t lost = 0;  // sequence gaps seen by the receiver
  bool sender_fifo = false;
  bool receiver_fifo = false;
  std::string error;  // the transport could not be set up (latency is then empty)
};

// Bytes each transport carries: sizeof(msgs::LaserScan).
std::size_t scan_bytes() noexcept;

TransportRun run_iceoryx(rt::Bus& bus, const BusOptions& options, const Progress& progress);
TransportRun run_uds(const BusOptions& options, const Progress& progress);
TransportRun run_mqueue(const BusOptions& options, const Progress& progress);

// All three, their ratios to iceoryx (UDS / iceoryx, mqueue / iceoryx), and the notes (a
// transport that failed, fs.mqueue.msgsize_max, scheduling fallbacks); then, with options.cases
// and options.pingpong, the payload sweep, the fan-out and the ping-pong between processes.
Section run_bus(rt::Bus& bus, const BusOptions& options, const Progress& progress);

}  // namespace pp::bench
