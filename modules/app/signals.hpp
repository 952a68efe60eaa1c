// Ctrl-C and SIGTERM ask the program to stop: the handler only sets a flag that the main loop
// polls (async-signal-safe). A second Ctrl-C kills the program as usual.
#pragma once

namespace pp::app {

void install_stop_handlers();
bool stop_requested() noexcept;

}  // namespace pp::app
