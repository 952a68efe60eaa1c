// Ping-pong between two processes: this one sends a 4 KB payload, a peer process (`picopilot-bench
// peer`, started from this executable) sends it back, over iceoryx, a Unix domain socket
// (SOCK_STREAM) or a pair of POSIX message queues. With busy polling on both sides (no thread
// wake-up in the path: what the transport itself costs) and with blocking receives beside it. One
// way is half the round trip, measured on CLOCK_MONOTONIC from the stamp (after the payload was
// written) to the echo's last byte.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bench/bus_latency.hpp"
#include "bench/section.hpp"
#include "rt/bus.hpp"

namespace pp::bench {

// Adds the series <transport>_pingpong_4KB (busy polling) and <transport>_pingpong_4KB_blocking,
// their ratios to iceoryx, notes and info to s. round_trips: 0 for the defaults (10000 busy,
// 2000 blocking).
void run_pingpong(rt::Bus& bus, std::size_t round_trips, const BusOptions& options, const Progress& progress,
                  Section& s);

// The peer's side (`picopilot-bench peer TRANSPORT MODE BYTES COUNT [ENDPOINTS...]`): echoes
// COUNT payloads, then exits 0; 3 exits without a payload for 3 s, 2 on bad arguments.
int run_pingpong_peer(const std::vector<std::string>& args);

}  // namespace pp::bench
