// Logging that never blocks a real-time thread: the caller formats into a fixed-size record and
// pushes it on a lock-free bounded queue; a logger thread prints it with a timestamp. When the
// queue is full the record is dropped and counted (the count is printed when the logger stops).
#pragma once

#include <atomic>
#include <cstdarg>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "rt/clock.hpp"

namespace pp::rt {

enum class LogLevel : uint8_t { info, warn, error };

class Logger {
 public:
  static constexpr std::size_t kCapacity = 1024;  // records
  static constexpr std::size_t kTextBytes = 232;  // longer messages are cut
  // Receives each finished line (with timestamp and level, without newline).
  using Sink = std::function<void(const std::string& line)>;

  Logger();
  ~Logger();  // stops
  Logger(const Logger&) = delete;
  Logger& operator=(const Logger&) = delete;

  // Real-time safe: formats, pushes, never blocks; false if dropped.
  bool log(LogLevel level, const char* fmt, ...) noexcept __attribute__((format(printf, 3, 4)));
  bool vlog(LogLevel level, const char* fmt, va_list args) noexcept;

  // Where lines go (default: stderr). Set before start() or flush().
  void set_sink(Sink sink) { sink_ = std::move(sink); }
  // Starts the printing thread; a sink given here replaces the current one.
  void start(Sink sink = {});
  // Prints everything queued, then "log: N messages dropped" if any were, and joins the thread.
  void stop();
  // Prints everything queued from the calling thread (when no logger thread runs). Returns lines.
  std::size_t flush();

  uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  uint64_t printed() const noexcept { return printed_.load(std::memory_order_relaxed); }
  bool running() const noexcept { return thread_.joinable(); }

  // The process-wide logger behind log_info/log_warn/log_error.
  static Logger& global();

 private:
  struct Impl;
  std::size_t drain();
  void emit(const std::string& line);

  std::unique_ptr<Impl> impl_;
  Sink sink_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> dropped_{0};
  std::atomic<uint64_t> printed_{0};
  uint64_t reported_drops_ = 0;
  Nanos epoch_;
};

void log_info(const char* fmt, ...) noexcept __attribute__((format(printf, 1, 2)));
void log_warn(const char* fmt, ...) noexcept __attribute__((format(printf, 1, 2)));
void log_error(const char* fmt, ...) noexcept __attribute__((format(printf, 1, 2)));

}  // namespace pp::rt
