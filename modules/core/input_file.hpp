// The check every input file (map, scenario, configuration, robot profile) passes before it is
// read: only a regular file below kMaxInputFileBytes. /dev/zero or a FIFO would be read until
// memory runs out, and a directory reads as an empty file ("got nothing"), which hides the mistake.
#pragma once

#include <sys/stat.h>

#include <cstdint>
#include <optional>
#include <string>

#include "core/result.hpp"

namespace pp {

// 16 MiB: the hospital map is 20 kB and a scenario a few hundred bytes.
constexpr std::uintmax_t kMaxInputFileBytes = 16u * 1024u * 1024u;

// An Error naming the file when `path` exists but is not something to read; nothing when it is a
// regular file below the limit, or does not exist (the caller's open then says so in its words).
// `what` names the file's role in the message, e.g. "the map file".
inline std::optional<Error> check_input_file(const std::string& path, const std::string& what) {
  if (path.empty()) return Error{"no file name given for " + what};
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  if (S_ISDIR(st.st_mode)) return Error{path + ": " + what + " is a directory, not a file"};
  if (!S_ISREG(st.st_mode)) {
    return Error{path + ": " + what + " is not a regular file (a device, FIFO or socket), so it is not read"};
  }
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxInputFileBytes) {
    return Error{path + ": " + what + " is " + std::to_string(static_cast<std::uintmax_t>(st.st_size)) +
                 " bytes, more than the limit of 16 MiB (" + std::to_string(kMaxInputFileBytes) + " bytes)"};
  }
  return std::nullopt;
}

}  // namespace pp
