// The installed layout is found from the executable's own path, so an install is relocatable
// (cmake --install --prefix anywhere) and nothing is compiled in but the build tree's location.
#include "app/data_paths.hpp"

#include <filesystem>
#include <optional>
#include <system_error>

namespace pp::app {
namespace {

namespace fs = std::filesystem;

// <prefix> when this executable is <prefix>/bin/picopilot outside its build tree.
std::optional<fs::path> installed_prefix() {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const fs::path build = fs::weakly_canonical(PICOPILOT_BUILD_DIR, ec);
  if (!ec && exe.parent_path() == build) return std::nullopt;
  if (exe.parent_path().filename() != "bin") return std::nullopt;
  return exe.parent_path().parent_path();
}

}  // namespace

std::string config_dir() {
  if (fs::is_regular_file("config/picopilot.yaml")) return fs::absolute("config").string();
  if (auto prefix = installed_prefix()) {
    return (*prefix == "/usr" ? fs::path("/etc/picopilot") : *prefix / "etc/picopilot").string();
  }
  return std::string(PICOPILOT_SOURCE_DIR) + "/config";
}

std::string data_dir() {
  if (fs::is_directory("maps")) return fs::current_path().string();
  if (auto prefix = installed_prefix()) return (*prefix / "share/picopilot").string();
  return PICOPILOT_SOURCE_DIR;
}

}  // namespace pp::app
