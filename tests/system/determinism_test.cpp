// Lockstep runs are deterministic through the whole pipeline (simulator, every controller task,
// the bus): the same scenario and seed give the same report byte for byte (wall time aside).
#include <catch2/catch.hpp>

#include "referee/report_json.hpp"
#include "system_fixture.hpp"

using namespace pp;

TEST_CASE("the hospital demo twice gives the same report; another seed does not") {
  const std::string first = referee::to_json(test::run_file("hospital_demo.yaml"), false);
  const std::string second = referee::to_json(test::run_file("hospital_demo.yaml"), false);
  CHECK(first == second);
  const std::string other = referee::to_json(
      test::run_file("hospital_demo.yaml", std::nullopt, {}, [](scenario::Scenario& s) { s.seed = 2; }), false);
  CHECK(other != first);
}

// Issue 17: a grid world (ray casting into the converted hospital's cells) is as deterministic.
TEST_CASE("the hospital demo on the grid map twice gives the same report") {
  const std::string first = referee::to_json(test::run_file("hospital_grid_demo.yaml"), false);
  const std::string second = referee::to_json(test::run_file("hospital_grid_demo.yaml"), false);
  CHECK(first == second);
}
