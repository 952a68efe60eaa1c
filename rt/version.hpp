// The version picopilot was built as and the git commit it was built from (cmake/version.cmake,
// filled in at configure time into the build folder's version.cpp).
#pragma once

#include <string>

namespace pp::rt {

// The project version with its suffix, e.g. "0.1.0" or "0.1.0+rebuild1".
const char* version() noexcept;
// `git describe --always --dirty` of the source tree, e.g. "2507ff7a1b2c"; "unknown" outside git.
const char* git_commit() noexcept;
// "picopilot 0.1.0 (git 2507ff7a1b2c)": what --version, the health table and systemd status show.
std::string version_line();

}  // namespace pp::rt
