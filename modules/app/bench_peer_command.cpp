// "picopilot bench-peer": the other process of `picopilot bench bus`'s ping-pong, started by it
// (not meant to be run by hand): echoes the payloads it receives over the transport it is given.
#include "app/cli.hpp"
#include "bench/bus_pingpong.hpp"

namespace pp::app {
namespace {

const bool registered = register_command({
    "bench-peer",
    "internal: the echoing process of `picopilot bench bus`'s ping-pong (started by it)",
    "Echoes COUNT payloads of BYTES bytes over TRANSPORT (iceoryx, uds or mqueue), polling busy or\n"
    "blocking, then exits 0; exits 3 when nothing came for 3 s, 2 on bad arguments. uds takes the\n"
    "inherited socket's descriptor, mqueue the two queue names (ping, pong). `picopilot bench bus`\n"
    "starts it; there is no reason to run it by hand.",
    {},
    "TRANSPORT MODE BYTES COUNT [ENDPOINT...]",
    [](const Args& args) { return bench::run_pingpong_peer(args.positionals()); },
});

}  // namespace
}  // namespace pp::app
