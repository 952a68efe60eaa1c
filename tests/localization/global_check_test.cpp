// The global check of the hypothesis (localization/global_check.hpp) on the shipped hospital map:
// the sweep's bookkeeping, that its candidates contain the true pose (also facing a wall, where
// most beams end on one surface), that they follow odometry, and, in the localizer, that a lost
// track after a kidnapping into a room is replaced within 2 s where the filter alone takes > 10 s.
#include "localization/global_check.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::loctest;

namespace {

map::Map hospital() {
  const auto m = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  REQUIRE(m.ok());
  return *m;
}

// Valid beam end points of a scan from `pose` (robot frame, the laser at the centre).
void beams(const World& w, const Pose2& pose, localization::Rng& rng, std::vector<double>& bx,
           std::vector<double>& by) {
  msgs::LaserScan scan{};
  cast_scan(w, pose, 0.01, rng, scan);
  bx.clear();
  by.clear();
  for (uint32_t i = 0; i < scan.count; ++i) {
    const double r = scan.ranges[i];
    if (!(r >= scan.range_min && r < scan.range_max)) continue;
    const double a = scan.angle_min + i * scan.angle_increment;
    bx.push_back(r * std::cos(a));
    by.push_back(r * std::sin(a));
  }
}

// Index of the first candidate within 0.3 m and 0.2 rad of `truth` at odometry `odom`, or -1.
int rank_of(const localization::GlobalCheck& gc, const Pose2& truth, const Pose2& odom) {
  for (int i = 0; i < gc.candidate_count(); ++i) {
    const Pose2 c = compose(gc.candidates()[i].correction, odom);
    if (std::hypot(c.x - truth.x, c.y - truth.y) < 0.3 && std::fabs(wrap_angle(c.theta - truth.theta)) < 0.2) return i;
  }
  return -1;
}

const std::vector<bool> kAllOpen(10, false);

}  // namespace

TEST_CASE("global check: a sweep takes global_check_scans steps and hands over sorted, distinct candidates") {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  localization::LikelihoodField field(map::static_segments(m), localization::all_door_segments(m), m.bounds,
                                      m.start_area, p);
  localization::GlobalCheck gc(field, p);
  CHECK(gc.headings() == 60);
  CHECK(gc.steps_per_sweep() == 30);
  CHECK(gc.positions() > 500);
  localization::Rng rng(1);
  std::vector<double> bx, by;
  beams(world_from_map(m, kAllOpen), {3.25, 0.5, 1.5}, rng, bx, by);
  const int n = static_cast<int>(bx.size());
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (int k = 1; k < 30; ++k) {
      REQUIRE_FALSE(gc.step(bx.data(), by.data(), n, {}));
      CHECK(gc.candidate_count() == 0);
    }
    REQUIRE(gc.step(bx.data(), by.data(), n, {}));
    REQUIRE(gc.candidate_count() == p.global_check_candidates);
    for (int i = 0; i < gc.candidate_count(); ++i) {
      const localization::GlobalCandidate& a = gc.candidates()[i];
      CHECK(a.score > 0.0);
      CHECK(a.score <= 1.0);
      if (i > 0) CHECK(a.score <= gc.candidates()[i - 1].score);
      for (int j = 0; j < i; ++j) {
        const Pose2& b = gc.candidates()[j].correction;
        const bool same = std::hypot(a.correction.x - b.x, a.correction.y - b.y) < p.global_check_separation &&
                          std::fabs(wrap_angle(a.correction.theta - b.theta)) < 0.35;
        CHECK_FALSE(same);
      }
    }
  }
  // A reset starts the sweep over: 29 more steps are not enough.
  for (int k = 0; k < 10; ++k) gc.step(bx.data(), by.data(), n, {});
  gc.reset();
  for (int k = 1; k < 30; ++k) REQUIRE_FALSE(gc.step(bx.data(), by.data(), n, {}));
  CHECK(gc.step(bx.data(), by.data(), n, {}));
  // No beams: nothing is scored and no sweep completes.
  CHECK_FALSE(gc.step(bx.data(), by.data(), 0, {}));
}

TEST_CASE("global check: the true pose is among the candidates of a sweep over the whole hospital") {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  localization::LikelihoodField field(map::static_segments(m), localization::all_door_segments(m), m.bounds,
                                      m.start_area, p);
  localization::GlobalCheck gc(field, p);
  const World w = world_from_map(m, kAllOpen);
  localization::Rng rng(5);
  std::vector<double> bx, by;
  int found = 0, first = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    // The first: 0.15 m from L3's west wall, facing it (the pose of an old failure, where most
    // beams end on that wall); then random free poses.
    Pose2 truth{0.65, 3.51, 3.11};
    if (t > 0) {
      const Vec2 c = field.cell_corner(field.free_cells()[rng.below(field.free_cells().size())]);
      truth = {c.x + 0.01, c.y + 0.01, rng.uniform(-kPi, kPi)};
    }
    beams(w, truth, rng, bx, by);
    bool done = false;
    for (int k = 0; k < 30 && !done; ++k) done = gc.step(bx.data(), by.data(), static_cast<int>(bx.size()), {});
    REQUIRE(done);
    const int rank = rank_of(gc, truth, {});
    if (t == 0) {
      INFO("facing the wall: rank " << rank);
      CHECK(rank >= 0);
    }
    found += rank >= 0 ? 1 : 0;
    first += rank == 0 ? 1 : 0;
  }
  std::printf("[global check] true pose among the %d candidates in %d of %d sweeps, first in %d\n",
              p.global_check_candidates, found, trials, first);
  CHECK(found >= 38);
  CHECK(first >= 34);
}

TEST_CASE("global check: candidates found on earlier scans of a sweep follow the odometry") {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  localization::LikelihoodField field(map::static_segments(m), localization::all_door_segments(m), m.bounds,
                                      m.start_area, p);
  localization::GlobalCheck gc(field, p);
  const World w = world_from_map(m, kAllOpen);
  localization::Rng rng(9);
  std::vector<double> bx, by;
  // Up the hallway at 0.45 m/s (1.5 cm per scan) and turning slowly; odometry in its own frame,
  // which starts at (0, 0, 0) where the map pose is `start`.
  const Pose2 start{3.25, -1.0, 1.57};
  const Pose2 step{0.015, 0.0, 0.004};
  Pose2 odom{};
  bool done = false;
  for (int k = 0; k < 30; ++k) {
    const Pose2 truth = compose(start, odom);
    beams(w, truth, rng, bx, by);
    done = gc.step(bx.data(), by.data(), static_cast<int>(bx.size()), odom);
    if (!done) odom = compose(odom, step);
  }
  REQUIRE(done);
  const Pose2 truth = compose(start, odom);
  const int rank = rank_of(gc, truth, odom);
  INFO("truth (" << truth.x << ", " << truth.y << ", " << truth.theta << "), rank " << rank);
  REQUIRE(rank >= 0);
  const Pose2 c = compose(gc.candidates()[rank].correction, odom);
  CHECK(std::hypot(c.x - truth.x, c.y - truth.y) < 0.1);
  CHECK(std::fabs(wrap_angle(c.theta - truth.theta)) < 0.05);
}

namespace {

struct KidnapRun {
  bool converged_before = false;
  int recovered_after = -1;  // scans after the kidnapping until converged and within 5 cm
  int wrong_converged = 0;   // scans converged more than 0.15 m off after the kidnapping
  double final_error = 0.0;
  uint64_t switches = 0;
};

// Up the hallway from the start area to (2.75, 3.25) facing L3's doorway (door 3), stopped; then
// carried 2 m west into L3, heading kept, and left standing there for `after` scans.
KidnapRun kidnap_into_l3(bool global_check, int after) {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  p.global_check = global_check;
  localization::Localizer loc(m, p);
  Drive drive(world_from_map(m, kAllOpen), {3.3, -2.5, 1.2}, 0.02, -0.015, 0.01, 43);
  const std::vector<Vec2> route = {{3.25, -1.5}, {3.25, 3.25}, {2.75, 3.25}};
  size_t wp = 0;
  for (int k = 0; k < 150 + 30 * 60 && wp < route.size(); ++k) {
    Twist t;
    if (k < 150) {
      t.w = 0.6;
    } else {
      if (norm(route[wp] - position(drive.truth())) < 0.05) ++wp;
      if (wp < route.size()) t = go_to(drive.truth(), route[wp], 0.45);
    }
    drive.step(loc, t);
  }
  REQUIRE(wp == route.size());
  // Turn to face west (the doorway) on the spot.
  for (int k = 0; k < 200 && std::fabs(wrap_angle(kPi - drive.truth().theta)) > 0.02; ++k) {
    Twist t;
    t.w = std::clamp(2.0 * wrap_angle(kPi - drive.truth().theta), -0.6, 0.6);
    drive.step(loc, t);
  }
  for (int k = 0; k < 30; ++k) drive.step(loc, {});
  KidnapRun r;
  const Sample before = drive.step(loc, {});
  r.converged_before = before.estimate.converged && before.error_xy < 0.05;
  const Pose2 t0 = drive.truth();
  drive.teleport({t0.x - 2.0, t0.y, t0.theta});
  for (int k = 0; k < after; ++k) {
    const Sample s = drive.step(loc, {});
    if (s.estimate.converged && s.error_xy > 0.15) ++r.wrong_converged;
    if (r.recovered_after < 0 && s.estimate.converged && s.error_xy < 0.05) r.recovered_after = k + 1;
    r.final_error = s.error_xy;
  }
  r.switches = loc.stats().global_switches;
  return r;
}

}  // namespace

TEST_CASE("global check: a kidnapping into a room is recovered within 2 s of a standing robot") {
  // Without the check the track notices (the flag drops within suspect_count scans), but the
  // particle filter's global search does not find the room within 10 s of a standing robot.
  const KidnapRun without = kidnap_into_l3(false, 300);
  std::printf("[kidnap into L3, no global check] wrong and converged for %d of 300 scans, recovered after %d\n",
              without.wrong_converged, without.recovered_after);
  REQUIRE(without.converged_before);
  CHECK(without.recovered_after < 0);
  CHECK(without.wrong_converged <= 2);
  CHECK(without.switches == 0);
  // With it, a sweep (30 scans) finds the room, the challenger wins 10 scans in a row, the filter
  // restarts there and converges again (54 scans when written).
  const KidnapRun with = kidnap_into_l3(true, 300);
  std::printf("[kidnap into L3, global check] recovered after %d scans, wrong and converged for %d, %lu switches\n",
              with.recovered_after, with.wrong_converged, static_cast<unsigned long>(with.switches));
  REQUIRE(with.converged_before);
  CHECK(with.switches >= 1);
  REQUIRE(with.recovered_after > 0);
  CHECK(with.recovered_after <= 60);
  CHECK(with.wrong_converged <= 2);
  CHECK(with.final_error < 0.05);
}
