// The shipped hospital map (maps/hospital.json) with this folder's ray caster: convergence from
// the start area for several unknown headings, accuracy over a drive through the hallway and two
// rooms with drifting odometry and a mix of open and closed doors, and a 2 m kidnapping along
// the hallway (the hardest direction: the side walls still agree). The integrator's full-stack
// run on the real simulator is the final check; this one pins the localizer alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::loctest;

namespace {

map::Map hospital() {
  const auto m = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  REQUIRE(m.ok());
  return *m;
}

// Doors 1 (left room) and 8 (right room) must be open: the drive goes through them.
const std::vector<bool> kDoorsClosed = {true, false, true, false, true, false, true, true, false, true};
// Up the hallway, into the left room through door 1, into the right room through door 8, to the
// top and back down to the start area.
const std::vector<Vec2> kRoute = {{3.25, 0.15}, {2.9, 0.15}, {1.4, 0.15}, {2.9, 0.15},  {3.25, 0.15}, {3.25, 3.85},
                                  {3.6, 3.85},  {4.9, 3.85}, {3.6, 3.85}, {3.25, 3.85}, {3.25, 6.0},  {3.25, -2.5}};

struct Run {
  std::vector<Sample> samples;
  int converged_at = -1;
  size_t route_done = 0;  // waypoints reached
};

Run drive_route(localization::Localizer& loc, Drive& drive, int spin_steps, int max_steps,
                const std::function<void(int, Drive&)>& event = nullptr) {
  Run r;
  for (int k = 0; k < max_steps && r.route_done < kRoute.size(); ++k) {
    if (event) event(k, drive);
    Twist t;
    if (k < spin_steps) {
      t.w = 0.6;
    } else {
      if (norm(kRoute[r.route_done] - position(drive.truth())) < 0.08) ++r.route_done;
      if (r.route_done >= kRoute.size()) break;
      t = go_to(drive.truth(), kRoute[r.route_done], 0.45);
    }
    r.samples.push_back(drive.step(loc, t));
    if (r.converged_at < 0 && r.samples.back().estimate.converged) r.converged_at = k;
  }
  return r;
}

int dishonest(const std::vector<Sample>& samples, int skip_from = -1, int skip_to = -1) {
  int bad = 0;
  for (const Sample& s : samples)
    if (!(s.step >= skip_from && s.step < skip_to) && s.estimate.converged && s.error_xy >= 0.15) ++bad;
  return bad;
}

double min_clearance(const std::vector<Sample>& samples) {
  double c = 1e9;
  for (const Sample& s : samples) c = std::min(c, s.clearance);
  return c;
}

}  // namespace

TEST_CASE("hospital: converges from the start area whatever the initial heading") {
  const map::Map m = hospital();
  for (const double heading : {-2.8, -1.2, 0.3, 1.6, 2.9}) {
    localization::LocalizationParams p;
    p.seed = static_cast<uint64_t>(100 + 10 * heading);
    localization::Localizer loc(m, p);
    Drive drive(world_from_map(m, kDoorsClosed), {3.1, -2.35, heading}, 0.02, -0.015, 0.01, 31);
    const Run r = drive_route(loc, drive, 150, 150);
    INFO("heading " << heading);
    std::printf("[hospital start %.1f] converged after %d scans\n", heading, r.converged_at);
    CHECK(r.converged_at >= 0);
    CHECK(r.converged_at < 150);
    CHECK(dishonest(r.samples) == 0);
  }
}

TEST_CASE("hospital: accurate over the route with drifting odometry and mixed doors") {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  World w = world_from_map(m, kDoorsClosed);
  add_box(w, 5.6, 4.6, 6.0, 5.0);  // unknown boxes in the right room and the hallway's top end
  add_box(w, 2.6, 6.2, 3.0, 6.6);
  Drive drive(w, {3.4, -2.6, 2.0}, 0.02, -0.02, 0.015, 37);
  const Run r = drive_route(loc, drive, 150, 30 * 240);
  const Errors e = errors(r.samples, static_cast<size_t>(std::max(0, r.converged_at)));
  std::printf("[hospital route] %zu scans, converged at %d: rmse_xy=%.4f m rmse_theta=%.3f deg max_xy=%.4f m\n",
              r.samples.size(), r.converged_at, e.rmse_xy, e.rmse_theta * 180.0 / kPi, e.max_xy);
  REQUIRE(r.route_done == kRoute.size());
  REQUIRE(min_clearance(r.samples) > 0.15);
  REQUIRE(r.converged_at >= 0);
  CHECK(r.converged_at < 150);
  CHECK(dishonest(r.samples) == 0);
  int converged = 0;
  for (const Sample& s : r.samples) converged += s.estimate.converged ? 1 : 0;
  CHECK(converged == static_cast<int>(r.samples.size()) - r.converged_at);
  CHECK(e.rmse_xy <= 0.03);
  CHECK(e.rmse_theta <= 1.0 * kPi / 180.0);
  CHECK(e.max_xy <= 0.10);
}

TEST_CASE("hospital: a 2 m kidnapping along the hallway is detected and recovered within 10 s") {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  Drive drive(world_from_map(m, kDoorsClosed), {3.4, -2.6, 2.0}, 0.02, -0.02, 0.015, 41);
  int kidnap_step = -1;
  const Run r = drive_route(loc, drive, 150, 30 * 240, [&](int k, Drive& d) {
    // On the hallway leg from y = 0.15 to 3.85, once past y = 1.2: 2 m further up.
    const Pose2 t = d.truth();
    if (kidnap_step < 0 && k > 600 && std::fabs(t.x - 3.25) < 0.05 && t.y > 1.2 && t.y < 1.6) {
      kidnap_step = k;
      d.teleport({t.x, t.y + 2.0, t.theta});
    }
  });
  REQUIRE(kidnap_step > 0);
  REQUIRE(r.samples[static_cast<size_t>(kidnap_step - 1)].estimate.converged);
  int lost_at = -1, recovered_at = -1;
  for (int k = kidnap_step; k < static_cast<int>(r.samples.size()); ++k) {
    const Sample& s = r.samples[static_cast<size_t>(k)];
    if (lost_at < 0 && !s.estimate.converged) lost_at = k;
    if (lost_at >= 0 && recovered_at < 0 && s.estimate.converged) recovered_at = k;
  }
  std::printf("[hospital kidnap] at scan %d: lost after %d scans, converged again after %d scans (%.2f s)\n",
              kidnap_step, lost_at - kidnap_step, recovered_at - kidnap_step, (recovered_at - kidnap_step) / 30.0);
  REQUIRE(lost_at >= 0);
  CHECK(lost_at - kidnap_step <= 5);
  REQUIRE(recovered_at >= 0);
  CHECK(recovered_at - kidnap_step <= 300);
  CHECK(dishonest(r.samples, kidnap_step, lost_at) == 0);
  const Errors e = errors(r.samples, static_cast<size_t>(recovered_at));
  std::printf("[hospital kidnap] after recovery: rmse_xy=%.4f m rmse_theta=%.3f deg max_xy=%.4f m\n", e.rmse_xy,
              e.rmse_theta * 180.0 / kPi, e.max_xy);
  CHECK(e.rmse_xy <= 0.03);
  CHECK(e.max_xy <= 0.10);
}

TEST_CASE("hospital: the far face of a thick wall is not in the field") {
  const map::Map m = hospital();
  localization::LocalizationParams p;
  localization::LikelihoodField field(map::static_segments(m), localization::all_door_segments(m), m.bounds,
                                      m.start_area, p);
  // The top wall is 0.2 m thick: inner face y = 6.5 (hallway side), outer face y = 6.7.
  double d;
  Vec2 q;
  REQUIRE(field.exact_distance({3.25, 6.68}, d, q));
  CHECK(d == Approx(0.18).margin(1e-9));
  CHECK(q.y == Approx(6.5).margin(1e-12));
  // The outer rectangle's four sides at least are dropped; every inner face is kept.
  CHECK(field.visible_static_segments() <= map::static_segments(m).size() - 4);
  CHECK(field.visible_static_segments() > map::static_segments(m).size() / 2);
}

namespace {

map::Map hospital_map(const std::string& which) {
  const std::string src = PICOPILOT_SOURCE_DIR;
  auto loaded = which == "json"
                    ? map::load_map(src + "/maps/hospital.json")
                    : map::load_map(src + "/maps/hospital_grid.yaml", src + "/maps/hospital_grid.side.yaml");
  REQUIRE(loaded.ok());
  return *loaded;
}

// The hospital demo's doors: L2's (1) closed, the others open.
std::vector<bool> demo_doors(const map::Map& m) {
  std::vector<bool> closed(m.doors.size(), false);
  closed[1] = true;
  return closed;
}

}  // namespace

TEST_CASE("hospital: a converged track takes in no random particles while a person stands in view") {
  // hospital_grid_full seed 9: a moving object 0.35 m from the robot hid a quarter of the scan,
  // the recovery averages called for random particles, one landed on the hospital's half-turn
  // alias (which explained the occluded scan better than the truth, on the JSON map's field as
  // on the grid's, while sending 62 % of its beams through walls), and the filter's mode and
  // spread went with it: the track was dropped on that one scan and the robot was lost for
  // 5.8 s. Replacing a track is the global check's job (a clear margin, 10 scans, no beam
  // through a wall); a tracked filter takes no random particles. Before that, 9 (JSON) and 11
  // (grid) of this drive's tracked resamplings injected some.
  for (const std::string& which : {std::string("json"), std::string("grid")}) {
    const map::Map m = hospital_map(which);
    localization::LocalizationParams p;
    localization::Localizer loc(m, p);
    const World base = world_from_map(m, kDoorsClosed);
    Drive drive(base, {3.4, -2.6, 2.0}, 0.02, -0.02, 0.015, 43);
    uint64_t resamplings = 0;
    int tracked_resamplings = 0, injected = 0;
    bool was_converged = false;
    Vec2 person{};
    const Run r = drive_route(loc, drive, 150, 30 * 240, [&](int k, Drive& d) {
      // A 0.3 m "person" (a box the map does not know) steps out 0.7 m ahead and 0.35 m to the
      // side of the robot and stands there for 1.5 s, every 3 s, so the scan's agreement keeps
      // dropping and coming back.
      d.world().solid = base.solid;
      if (k > 150 && k % 90 < 45) {
        if (k % 90 == 0) {
          const Pose2 t = d.truth();
          const double c = std::cos(t.theta), s = std::sin(t.theta);
          const double side = (k / 90) % 2 == 0 ? 0.35 : -0.35;
          person = {t.x + 0.7 * c - side * s, t.y + 0.7 * s + side * c};
        }
        add_box(d.world(), person.x - 0.15, person.y - 0.15, person.x + 0.15, person.y + 0.15);
      }
      // The previous step's resampling, judged by whether the filter was tracking before it.
      if (loc.stats().resamplings != resamplings && was_converged) {
        ++tracked_resamplings;
        if (loc.stats().last_injection > 0.0) ++injected;
      }
      resamplings = loc.stats().resamplings;
      was_converged = loc.estimate().converged;
    });
    const Errors e = errors(r.samples, static_cast<size_t>(std::max(0, r.converged_at)));
    std::printf(
        "[hospital %s, person in view] converged at %d, %d resamplings while tracking, %d with injection, "
        "rmse_xy=%.4f m max_xy=%.4f m, lost events %llu\n",
        which.c_str(), r.converged_at, tracked_resamplings, injected, e.rmse_xy, e.max_xy,
        static_cast<unsigned long long>(loc.stats().lost_events));
    INFO(which);
    REQUIRE(r.route_done == kRoute.size());
    REQUIRE(r.converged_at >= 0);
    CHECK(tracked_resamplings > 10);
    CHECK(injected == 0);
    CHECK(dishonest(r.samples) == 0);
    CHECK(e.rmse_xy <= 0.03);
    CHECK(e.max_xy <= 0.10);
  }
}

TEST_CASE("hospital: beams through an open doorway past a jamb's end are not through a wall") {
  // At (3.39, -2.73) facing 1.70 rad in the start area, four beams of the hundred checked pass
  // the ends of door jambs (doors 0, 5 and 7) within a field cell and touched the jambs' raster:
  // the true pose scored 4 % see-through, over the 3 % a converging pose may have, and never
  // converged (12 of 12 seeds restarted globally, on both maps).
  for (const std::string which : {"json", "grid"}) {
    const map::Map m = hospital_map(which);
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      localization::LocalizationParams p;
      p.seed = seed;
      localization::Localizer loc(m, p);
      Drive drive(world_from_map(m, demo_doors(m)), {3.39, -2.73, 1.70}, 0.0, 0.0, 0.0, seed);
      Sample last;
      double worst_through = 0.0;
      for (int k = 0; k < 60; ++k) {
        last = drive.step(loc, Twist{});
        if (last.estimate.converged) worst_through = std::max(worst_through, loc.stats().last_see_through);
      }
      INFO(which << " seed " << seed);
      CHECK(last.estimate.converged);
      CHECK(last.error_xy < 0.02);
      CHECK(loc.stats().stuck_restarts == 0);
      CHECK(worst_through <= p.see_through_converged);
    }
  }
}

TEST_CASE("hospital: a cloud stuck beside the truth looks round itself before a global restart") {
  // hospital_grid_demo seed 10: the start-area cloud settled 0.2 m up the hallway from the truth,
  // where the scan agrees with the map as well along the hallway's walls but sends a fifth of its
  // beams through the side openings. The see-through gate kept it from converging; the global
  // restart then settled on the hallway's far end, which fits a scan of a near wall, and the robot
  // was lost for 8.7 s. Here the start area is a 2 cm square at that neighbour of the truth.
  for (const std::string which : {"json", "grid"}) {
    map::Map m = hospital_map(which);
    const Pose2 truth{3.39, -2.60, 1.55};
    const double x0 = truth.x - 0.01, x1 = truth.x + 0.01, y0 = truth.y + 0.19, y1 = truth.y + 0.21;
    m.start_area =
        map::Polygon{{{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}}};
    for (const double radius : {0.0, 0.3}) {
      localization::LocalizationParams p;
      p.stuck_search_radius = radius;
      localization::Localizer loc(m, p);
      Drive drive(world_from_map(m, demo_doors(m)), truth, 0.0, 0.0, 0.0, 7);
      Sample last;
      int converged_at = -1;
      for (int k = 0; k < 90 && converged_at < 0; ++k) {
        last = drive.step(loc, Twist{});
        if (last.estimate.converged) converged_at = k;
      }
      std::printf(
          "[hospital %s, stuck cloud, search radius %.1f] stuck %llu, found near %llu, global %llu, "
          "converged at scan %d, error %.3f m\n",
          which.c_str(), radius, static_cast<unsigned long long>(loc.stats().stuck_restarts),
          static_cast<unsigned long long>(loc.stats().stuck_found_near),
          static_cast<unsigned long long>(loc.stats().global_relocalizations), converged_at, last.error_xy);
      INFO(which << " radius " << radius);
      CHECK(loc.stats().stuck_restarts == 1);
      if (radius == 0.0) {
        CHECK(loc.stats().global_relocalizations == 1);  // the case arises: without the search, a global restart
      } else {
        CHECK(loc.stats().stuck_found_near == 1);
        CHECK(loc.stats().global_relocalizations == 0);
        CHECK(converged_at >= 0);
        CHECK(last.error_xy < 0.02);
      }
    }
  }
}
