// The lock-free log queue (iceoryx hoofs' LockFreeQueue, multi-producer) and the logger thread.
#include "rt/log.hpp"

#include <semaphore.h>

#include <cerrno>
#include <cstdio>
#include <ctime>

#include "iceoryx_hoofs/concurrent/lockfree_queue.hpp"

namespace pp::rt {

namespace {
struct Record {
  Nanos stamp = 0;
  LogLevel level = LogLevel::info;
  char text[Logger::kTextBytes] = {};
};

const char* level_tag(LogLevel level) {
  switch (level) {
    case LogLevel::info:
      return "I";
    case LogLevel::warn:
      return "W";
    case LogLevel::error:
      return "E";
  }
  return "?";
}
}  // namespace

struct Logger::Impl {
  iox::concurrent::LockFreeQueue<Record, Logger::kCapacity> queue;
  sem_t wake{};
  Impl() { sem_init(&wake, 0, 0); }
  ~Impl() { sem_destroy(&wake); }
};

Logger::Logger() : impl_(std::make_unique<Impl>()), epoch_(monotonic_now()) {}

Logger::~Logger() { stop(); }

bool Logger::vlog(LogLevel level, const char* fmt, va_list args) noexcept {
  Record r;
  r.stamp = monotonic_now();
  r.level = level;
  std::vsnprintf(r.text, sizeof r.text, fmt, args);
  if (!impl_->queue.tryPush(r)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  sem_post(&impl_->wake);  // never blocks
  return true;
}

bool Logger::log(LogLevel level, const char* fmt, ...) noexcept {
  va_list args;
  va_start(args, fmt);
  const bool ok = vlog(level, fmt, args);
  va_end(args);
  return ok;
}

void Logger::emit(const std::string& line) {
  if (sink_) {
    sink_(line);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  printed_.fetch_add(1, std::memory_order_relaxed);
}

std::size_t Logger::drain() {
  std::size_t n = 0;
  while (auto r = impl_->queue.pop()) {
    char head[32];
    std::snprintf(head, sizeof head, "[%11.6f] %s ", to_seconds(r->stamp - epoch_), level_tag(r->level));
    emit(std::string(head) + r->text);
    ++n;
  }
  return n;
}

std::size_t Logger::flush() { return drain(); }

void Logger::start(Sink sink) {
  if (thread_.joinable()) return;
  if (sink) sink_ = std::move(sink);
  stop_.store(false);
  thread_ = std::thread([this] {
    while (!stop_.load()) {
      timespec ts{};
      clock_gettime(CLOCK_REALTIME, &ts);
      ts.tv_nsec += 100 * kNanosPerMilli;
      if (ts.tv_nsec >= kNanosPerSecond) {
        ts.tv_sec += 1;
        ts.tv_nsec -= kNanosPerSecond;
      }
      sem_timedwait(&impl_->wake, &ts);
      drain();
    }
    drain();
  });
}

void Logger::stop() {
  if (thread_.joinable()) {
    stop_.store(true);
    sem_post(&impl_->wake);
    thread_.join();
  } else {
    drain();
  }
  const uint64_t total = dropped_.load();
  const uint64_t d = total - reported_drops_;
  reported_drops_ = total;
  if (d != 0) emit("log: " + std::to_string(d) + " messages dropped (queue full)");
}

Logger& Logger::global() {
  static Logger logger;
  return logger;
}

#define PP_RT_LOG_FN(name, level)            \
  void name(const char* fmt, ...) noexcept { \
    va_list args;                            \
    va_start(args, fmt);                     \
    Logger::global().vlog(level, fmt, args); \
    va_end(args);                            \
  }
PP_RT_LOG_FN(log_info, LogLevel::info)
PP_RT_LOG_FN(log_warn, LogLevel::warn)
PP_RT_LOG_FN(log_error, LogLevel::error)
#undef PP_RT_LOG_FN

}  // namespace pp::rt
