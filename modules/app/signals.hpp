// Ctrl-C and SIGTERM ask the program to stop: the handler only sets a flag that the main loop
// polls (async-signal-safe). Another signal more than a second later kills the program as usual;
// duplicates within that second (a terminal or `timeout` signalling both the process and its
// group) are ignored.
#pragma once

namespace pp::app {

void install_stop_handlers();
bool stop_requested() noexcept;

}  // namespace pp::app
