// Temporary files and edits for the bad-input sweep.
#include "bad_files.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace bad_input {

namespace fs = std::filesystem;

namespace {
struct TempDir {
  std::string path;
  TempDir() {
    path = (fs::temp_directory_path() / ("picopilot_bad_input_" + std::to_string(::getpid()))).string();
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
}  // namespace

const std::string& temp_dir() {
  static const TempDir dir;
  return dir.path;
}

std::string write_file(const std::string& name, const std::string& text) {
  std::string path = temp_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
  return path;
}

std::string edit(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  INFO("the good file has no '" << from << "'");
  REQUIRE(at != std::string::npos);
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

void check_cases(const std::vector<Case>& cases, const std::string& stem, const std::string& ext,
                 const std::string& separator, const LoadError& load_error) {
  int n = 0;
  for (const Case& c : cases) {
    DYNAMIC_SECTION(stem << " " << ++n << ": " << c.name) {
      const std::string path = write_file(stem + "_" + std::to_string(n) + ext, c.text);
      const std::string error = load_error(path);
      INFO(error);
      CHECK(error.rfind(path + separator, 0) == 0);
      for (const std::string& e : c.expect) CHECK(error.find(e) != std::string::npos);
    }
  }
}

void check_file_kinds(const std::string& kind, const std::string& ext, const LoadError& load_error) {
  SECTION("a directory") {
    const std::string dir = temp_dir() + "/a_" + kind + "_folder" + ext;
    fs::create_directories(dir);
    CHECK(load_error(dir) == dir + ": the " + kind + " file is a directory, not a file");
  }
  SECTION("an endless device") {
    CHECK(load_error("/dev/zero") ==
          "/dev/zero: the " + kind + " file is not a regular file (a device, FIFO or socket), so it is not read");
  }
  SECTION("a file of 17 MiB") {
    const std::string path = write_file("huge_" + kind + ext, "");
    fs::resize_file(path, 17u * 1024u * 1024u);  // sparse: no 17 MiB written
    CHECK(load_error(path) ==
          path + ": the " + kind + " file is 17825792 bytes, more than the limit of 16 MiB (16777216 bytes)");
  }
}

}  // namespace bad_input
