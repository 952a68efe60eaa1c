// The 5 cm stop as a property: random teleop in random rooms with boxes. Each run draws a room (3-6 m a
// side, turned anywhere), up to four boxes, a start with its turning circle clear (the one thing the
// monitor assumes when switched on, start_turning_radius), and a sequence of requests in any direction
// (backward included) at any speed up to the limits, each held 0.2-3 s. The robot obeys the monitor's command; the true
// clearance of the footprint to every wall and box must stay >= 5 cm in every run. The seeds of the
// runs that fail are printed, so one can be replayed alone (PICOPILOT_PROPERTY_SEED=N).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "safety_test_world.hpp"

using namespace pp;
using namespace pp::safety;
using namespace pp::safety::test;

namespace {

constexpr double kRunSeconds = 12.0;

struct PropertyRun {
  double min_clearance = 0.0;
  double moved = 0.0;  // m the robot's centre travelled
};

// A rectangle's sides, centred at c, turned by theta.
std::vector<Segment> rectangle(Vec2 c, double length, double width, double theta) {
  const Pose2 at{c.x, c.y, theta};
  const double hx = length / 2.0, hy = width / 2.0;
  const Vec2 p[4] = {transform(at, {-hx, -hy}), transform(at, {hx, -hy}), transform(at, {hx, hy}),
                     transform(at, {-hx, hy})};
  return {{p[0], p[1]}, {p[1], p[2]}, {p[2], p[3]}, {p[3], p[0]}};
}

double distance_to_walls(Vec2 p, const std::vector<Segment>& walls) {
  double best = 1e9;
  for (const Segment& s : walls) best = std::min(best, distance(p, s));
  return best;
}

// The monitor as it runs: min_clearance as config/picopilot.yaml ships it (5 cm + 1 cm of laser noise).
SafetyParams shipped_params() {
  SafetyParams p;
  p.min_clearance = 0.06;
  return p;
}

PropertyRun run_once(uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  World w(shipped_params());
  const double start_clear = start_turning_radius(w.params);
  const double room_x = uniform(3.0, 6.0), room_y = uniform(3.0, 6.0), room_theta = uniform(-M_PI, M_PI);
  w.walls = rectangle({0.0, 0.0}, room_x, room_y, room_theta);
  const Pose2 room_pose{0.0, 0.0, room_theta};
  const int boxes = static_cast<int>(uniform(0.0, 5.0));
  for (int i = 0; i < boxes; ++i) {
    const Vec2 c = transform(
        room_pose, {uniform(-room_x / 2 + 0.3, room_x / 2 - 0.3), uniform(-room_y / 2 + 0.3, room_y / 2 - 0.3)});
    const auto b = rectangle(c, uniform(0.2, 0.6), uniform(0.2, 0.6), uniform(-M_PI, M_PI));
    w.walls.insert(w.walls.end(), b.begin(), b.end());
  }
  // A start inside the room (not inside a box) with its start disc clear.
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 p = transform(room_pose, {uniform(-room_x / 2, room_x / 2), uniform(-room_y / 2, room_y / 2)});
    if (distance_to_walls(p, w.walls) <= start_clear) continue;
    bool inside_box = false;
    for (std::size_t s = 4; s + 3 < w.walls.size(); s += 4) {
      // Inside a convex box: on the same side of all four sides.
      int left = 0;
      for (std::size_t k = 0; k < 4; ++k) left += cross(w.walls[s + k].b - w.walls[s + k].a, p - w.walls[s + k].a) > 0;
      inside_box = inside_box || left == 4 || left == 0;
    }
    if (inside_box) continue;
    w.pose = {p.x, p.y, uniform(-M_PI, M_PI)};
    break;
  }
  w.rng = static_cast<uint32_t>(seed * 2654435761u + 1);
  w.run(0.3);
  PropertyRun result;
  double t = 0.0;
  Vec2 last = position(w.pose);
  while (t < kRunSeconds) {
    const double hold = uniform(0.2, 3.0);
    const double speed = uniform(0.0, 1.0) < 0.2 ? 0.5 : uniform(0.0, 0.5);
    const double direction = uniform(-M_PI, M_PI);
    const double turn = uniform(0.0, 1.0) < 0.3 ? 0.0 : uniform(-1.2, 1.2);
    const bool translate = uniform(0.0, 1.0) < 0.85;
    w.request = {translate ? speed * std::cos(direction) : 0.0, translate ? speed * std::sin(direction) : 0.0, turn};
    for (double done = 0.0; done < hold; done += 0.1) {
      w.run(0.1);
      result.moved += norm(position(w.pose) - last);
      last = position(w.pose);
    }
    t += hold;
  }
  result.min_clearance = w.min_clearance;
  return result;
}

// Runs seeds [first, first + runs); PICOPILOT_PROPERTY_SEED=N replays seed N alone instead.
void check_seeds(uint64_t first, uint64_t runs) {
  if (const char* s = std::getenv("PICOPILOT_PROPERTY_SEED")) {
    first = std::strtoull(s, nullptr, 10);
    runs = 1;
  }
  std::vector<uint64_t> failed;
  double worst = 1e9, moved = 0.0;
  for (uint64_t seed = first; seed < first + runs; ++seed) {
    const PropertyRun r = run_once(seed);
    worst = std::min(worst, r.min_clearance);
    moved += r.moved;
    if (r.min_clearance < 0.05) {
      failed.push_back(seed);
      std::printf("property run seed %llu: min clearance %.4f m\n", static_cast<unsigned long long>(seed),
                  r.min_clearance);
    }
  }
  std::printf("property: seeds %llu..%llu, %zu below 5 cm, worst min clearance %.4f m, %.1f m driven in all\n",
              static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + runs - 1), failed.size(),
              worst, moved);
  std::string seeds;
  for (uint64_t s : failed) seeds += std::to_string(s) + " ";
  INFO("failing seeds: " << seeds);
  CHECK(failed.empty());
  // Not a test that cannot fail by standing still: the robot must really drive about.
  CHECK(moved > 0.5 * static_cast<double>(runs));
}

}  // namespace

// 1000 runs in four parts, so that ctest can run them side by side.
TEST_CASE("random teleop in random rooms with boxes, seeds 1-250: never closer than 5 cm", "[safety][property]") {
  check_seeds(1, 250);
}
TEST_CASE("random teleop in random rooms with boxes, seeds 251-500: never closer than 5 cm", "[safety][property]") {
  check_seeds(251, 250);
}
TEST_CASE("random teleop in random rooms with boxes, seeds 501-750: never closer than 5 cm", "[safety][property]") {
  check_seeds(501, 250);
}
TEST_CASE("random teleop in random rooms with boxes, seeds 751-1000: never closer than 5 cm", "[safety][property]") {
  check_seeds(751, 250);
}
