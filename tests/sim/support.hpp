// Helpers shared by the simulator tests: scenarios and parameters for exact (noise-free) checks.
#pragma once

#include <catch2/catch.hpp>

#include "map/map.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace pp::sim::test {

constexpr int64_t kMs = 1'000'000;
constexpr int64_t kSec = 1'000'000'000;

inline scenario::Scenario drive_scenario(Pose2 start = {}, uint64_t seed = 1) {
  scenario::Scenario s;
  s.source = "test";
  s.mission = scenario::Mission::drive;
  s.start = start;
  s.seed = seed;
  return s;
}

// No laser noise, no wheel drift, commands applied instantly: every quantity has a closed form.
inline SimParams exact_params() {
  SimParams p;
  p.range_noise_sigma = 0.0;
  p.wheel_factor_max = 0.0;
  p.max_linear_accel = 0.0;
  p.max_angular_accel = 0.0;
  return p;
}

inline World make_world(const map::Map& map, const scenario::Scenario& sc, const SimParams& p = exact_params()) {
  Result<World> w = World::create(map, sc, p);
  INFO(w.error());
  REQUIRE(w.ok());
  return std::move(w.value());
}

inline map::Map empty_map() { return map::Map{}; }

}  // namespace pp::sim::test
