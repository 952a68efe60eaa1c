// Kidnapping end to end in lockstep (issue 5): maps/scenarios/hospital_kidnap.yaml, the robot
// carried 2 m on its way to cabinet 4, for several seeds and kidnap times, judged by the referee
// from the truth: the estimate is back (converged and within the referee's lost error) within 10 s,
// and the mission still succeeds without a collision. The cases include those that once failed:
// seed 5 at 12 s (converged on a wrong pose in the hallway, never noticed) and the 16 s kidnaps
// into room L4 next to a wall, where the old track kept agreeing just enough for 20 s and more.
#include <catch2/catch.hpp>
#include <sstream>

#include "referee/referee.hpp"
#include "system_fixture.hpp"

using namespace pp;

namespace {

struct Case {
  uint64_t seed;
  double kidnap_s;
};

}  // namespace

TEST_CASE("kidnapping: the referee sees the estimate recover within 10 s and the mission succeed") {
  const Case cases[] = {{5, 12.0},  {1, 8.0},   {3, 8.0},   {2, 20.0},  {4, 16.0}, {5, 16.0},
                        {11, 16.0}, {19, 16.0}, {20, 16.0}, {10, 25.0}, {8, 30.0}, {14, 30.0}};
  for (const Case& c : cases) {
    int kidnaps = 0;
    const referee::Report r = test::run_file("hospital_kidnap.yaml", std::nullopt, {}, [&](scenario::Scenario& s) {
      s.seed = c.seed;
      for (scenario::Fault& f : s.faults) {
        if (f.kind != scenario::FaultKind::kidnap) continue;
        f.from_s = f.to_s = c.kidnap_s;
        ++kidnaps;
      }
    });
    std::ostringstream what;
    what << "seed " << c.seed << ", kidnapped at " << c.kidnap_s << " s: longest lost " << r.localization.longest_lost_s
         << " s";
    for (const std::string& f : r.failures) what << "\n  " << f;
    INFO(what.str());
    REQUIRE(kidnaps == 1);
    CHECK(r.localization.converged);
    // The kidnapping happened and the referee saw the estimate off for a while...
    CHECK(r.localization.longest_lost_s > 0.0);
    // ... and no longer than the issue allows.
    CHECK(r.localization.longest_lost_s <= 10.0);
    CHECK(r.success);
    CHECK(r.collisions == 0);
    CHECK(r.cabinets_visited == std::vector<int>{4, 0});
  }
}
