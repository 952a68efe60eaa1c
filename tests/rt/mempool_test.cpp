// The bus mempools fit every message, and config/roudi.toml (for iox-roudi) lists the same pools.
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "msgs/all.hpp"
#include "rt/bus.hpp"

using namespace pp;

TEST_CASE("bus mempools: each message type fits a pool, the big ones where expected", "[mempool]") {
  CHECK(rt::mempool_for(sizeof(msgs::LaserScan)) == 8192);
  CHECK(rt::mempool_for(sizeof(msgs::Obstacles)) == 8192);
  CHECK(rt::mempool_for(sizeof(msgs::Path)) == 16384);
  CHECK(rt::mempool_for(sizeof(msgs::MissionEvent)) == 256);
  for (std::size_t size :
       {sizeof(msgs::Odometry), sizeof(msgs::BaseCommand), sizeof(msgs::GroundTruth), sizeof(msgs::PoseEstimate),
        sizeof(msgs::NavGoal), sizeof(msgs::NavStatus), sizeof(msgs::SafetyStatus), sizeof(msgs::ThreadHealth)}) {
    CHECK(rt::mempool_for(size) == 128);
  }
  CHECK(rt::mempool_for(16385) == 0);
  std::size_t total = 0;
  for (const auto& p : rt::bus_mempools()) total += std::size_t{p.payload_bytes} * p.count;
  CHECK(total < 4 * 1024 * 1024);  // small, not iceoryx's 150 MB default
}

TEST_CASE("bus mempools: config/roudi.toml matches the embedded RouDi's pools", "[mempool]") {
  std::ifstream in(std::string(PICOPILOT_SOURCE_DIR) + "/config/roudi.toml");
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex pool(R"(\[\[segment\.mempool\]\]\s*size\s*=\s*(\d+)\s*count\s*=\s*(\d+))");
  std::vector<rt::MemPool> found;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), pool); it != std::sregex_iterator(); ++it) {
    found.push_back({static_cast<uint32_t>(std::stoul((*it)[1])), static_cast<uint32_t>(std::stoul((*it)[2]))});
  }
  const auto& expected = rt::bus_mempools();
  REQUIRE(found.size() == expected.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    CHECK(found[i].payload_bytes == expected[i].payload_bytes);
    CHECK(found[i].count == expected[i].count);
  }
}
