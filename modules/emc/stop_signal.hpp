// Ctrl-C in an emc program: IO::ok() turns false (as ros::ok() did on the course's framework).
// The handler only sets a flag and restores the default action, so a second Ctrl-C kills a
// program that never looks at ok(). A handler the program installed itself is left alone.
#pragma once

namespace pp::emc {

void install_stop_handlers() noexcept;  // SIGINT and SIGTERM; idempotent
bool stop_requested() noexcept;

}  // namespace pp::emc
