// Logger: formatting, order, several producers, drops when full (counted and reported).
#include "rt/log.hpp"

#include <catch2/catch.hpp>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

using namespace pp::rt;

namespace {
struct Lines {
  std::mutex mutex;
  std::vector<std::string> lines;
  Logger::Sink sink() {
    return [this](const std::string& l) {
      std::lock_guard<std::mutex> lock(mutex);
      lines.push_back(l);
    };
  }
};
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

TEST_CASE("log: the logger thread prints records in order with level and timestamp", "[log]") {
  Lines out;
  Logger logger;
  logger.start(out.sink());
  CHECK(logger.running());
  CHECK(logger.log(LogLevel::info, "scan %d of %s", 7, "base"));
  CHECK(logger.log(LogLevel::warn, "late by %.1f ms", 2.5));
  CHECK(logger.log(LogLevel::error, "stop"));
  logger.stop();
  CHECK_FALSE(logger.running());
  REQUIRE(out.lines.size() == 3);
  CHECK(ends_with(out.lines[0], "] I scan 7 of base"));
  CHECK(ends_with(out.lines[1], "] W late by 2.5 ms"));
  CHECK(ends_with(out.lines[2], "] E stop"));
  CHECK(out.lines[0][0] == '[');
  CHECK(logger.printed() == 3);
  CHECK(logger.dropped() == 0);
}

TEST_CASE("log: a full queue drops, counts, and reports the drops at stop", "[log]") {
  Lines out;
  Logger logger;  // no thread: nothing drains while we push
  logger.set_sink(out.sink());
  int accepted = 0;
  for (std::size_t i = 0; i < Logger::kCapacity + 10; ++i) {
    if (logger.log(LogLevel::info, "m%zu", i)) ++accepted;
  }
  CHECK(accepted == static_cast<int>(Logger::kCapacity));
  CHECK(logger.dropped() == 10);
  CHECK(logger.flush() == Logger::kCapacity);
  CHECK(ends_with(out.lines.front(), " m0"));
  CHECK(ends_with(out.lines.back(), " m" + std::to_string(Logger::kCapacity - 1)));
  logger.stop();
  REQUIRE(out.lines.size() == Logger::kCapacity + 1);
  CHECK(out.lines.back() == "log: 10 messages dropped (queue full)");
  CHECK(logger.log(LogLevel::info, "after"));  // room again
}

TEST_CASE("log: several producers, each one's records stay in order", "[log]") {
  Lines out;
  Logger logger;
  logger.start(out.sink());
  std::vector<std::thread> producers;
  for (int p = 0; p < 4; ++p) {
    producers.emplace_back([&logger, p] {
      for (int i = 0; i < 200; ++i) logger.log(LogLevel::info, "p%d %d", p, i);
    });
  }
  for (auto& t : producers) t.join();
  logger.stop();
  CHECK(logger.dropped() == 0);  // 800 records fit in the queue even if nothing drained
  REQUIRE(out.lines.size() == 800);
  std::vector<int> next(4, 0);
  for (const std::string& l : out.lines) {
    const auto at = l.find("] I p");
    REQUIRE(at != std::string::npos);
    const int p = l[at + 5] - '0';
    const int i = std::stoi(l.substr(at + 7));
    CHECK(i == next[p]);
    next[p] = i + 1;
  }
}

TEST_CASE("log: long messages are cut to the record size", "[log]") {
  Lines out;
  Logger logger;
  logger.set_sink(out.sink());
  logger.log(LogLevel::info, "%s", std::string(1000, 'x').c_str());
  logger.flush();
  REQUIRE(out.lines.size() == 1);
  const auto text = out.lines[0].substr(out.lines[0].find("] I ") + 4);
  CHECK(text == std::string(Logger::kTextBytes - 1, 'x'));
}
