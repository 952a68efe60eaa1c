// Global planner: exact A* costs (hand-computed and against Dijkstra), obstacles respected,
// approach points for goals near walls, no-route status, escape from a lethal start, bounded paths.
#include "planning/global_planner.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <queue>
#include <random>
#include <vector>

#include "planning/grid_line.hpp"

using namespace pp;
using namespace pp::planning;

namespace {

const double kSqrt2 = std::sqrt(2.0);

GridSpec grid(int rows, int cols, double res = 0.05) {
  GridSpec g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = res;
  return g;
}

CostmapConfig no_inflation() {
  CostmapConfig c;
  c.lethal_radius = 0.0;
  c.circumscribed_radius = 0.0;
  c.preferred_radius = 0.0;
  return c;
}

Pose2 at_cell(const GridSpec& g, int row, int col, double theta = 0.0) {
  const Vec2 p = cell_centre(g, row, col);
  return {p.x, p.y, theta};
}

// Reference: plain Dijkstra with the planner's own traversal rule (8-connected, no corner cutting).
double dijkstra(const Costmap& cm, const Traversal& rule, int start, int goal) {
  const GridSpec& g = cm.spec();
  const int n = g.rows * g.cols;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0.0;
  open.push({0.0, start});
  const int dr[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  const int dc[8] = {1, -1, 0, 0, 1, -1, 1, -1};
  while (!open.empty()) {
    auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (u == goal) return d;
    const int ur = u / g.cols, uc = u % g.cols;
    for (int k = 0; k < 8; ++k) {
      const int r = ur + dr[k], c = uc + dc[k];
      if (!rule.passable(cm, r, c)) continue;
      if (k >= 4 && (!rule.passable(cm, ur, c) || !rule.passable(cm, r, uc))) continue;
      const double nd = d + rule.cost_of(cm.cost(r, c), (k >= 4 ? kSqrt2 : 1.0) * g.resolution);
      const int v = r * g.cols + c;
      if (nd < dist[v]) {
        dist[v] = nd;
        open.push({nd, v});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// Every smoothed path segment crosses only passable cells.
bool path_passable(const msgs::Path& path, const Costmap& cm, const Traversal& rule) {
  for (uint32_t i = 0; i + 1 < path.count; ++i) {
    bool ok = true;
    trace_line(cm.spec(), position(path.poses[i]), position(path.poses[i + 1]), [&](int r, int c, double) {
      if (!rule.passable(cm, r, c)) ok = false;
      return ok;
    });
    if (!ok) return false;
  }
  return true;
}

// Two rooms side by side separated by a wall at x = 3 with two doorways (lower y 0.5-1.5, upper
// y 4.5-5.5); the outer box is 6 x 6 m.
struct TwoDoorWorld {
  GridSpec spec = grid(130, 130);
  Costmap cm;
  int lower = -1, upper = -1;
  TwoDoorWorld() : cm(spec_with_origin()) {
    const double L = 6.0;
    cm.add_static_segment({{0, 0}, {L, 0}});
    cm.add_static_segment({{L, 0}, {L, L}});
    cm.add_static_segment({{L, L}, {0, L}});
    cm.add_static_segment({{0, L}, {0, 0}});
    cm.add_static_segment({{3, 0}, {3, 0.5}});
    cm.add_static_segment({{3, 1.5}, {3, 4.5}});
    cm.add_static_segment({{3, 5.5}, {3, L}});
    lower = cm.add_door(box(3.0, 1.0));
    upper = cm.add_door(box(3.0, 5.0));
    cm.update(0.0);
  }
  static GridSpec spec_with_origin() {
    GridSpec g = grid(130, 130);
    g.origin_x = -0.25;
    g.origin_y = -0.25;
    return g;
  }
  static std::vector<Segment> box(double x, double y) {  // 0.2 deep, 1.0 wide door polygon
    return {{{x - 0.1, y - 0.5}, {x + 0.1, y - 0.5}},
            {{x + 0.1, y - 0.5}, {x + 0.1, y + 0.5}},
            {{x + 0.1, y + 0.5}, {x - 0.1, y + 0.5}},
            {{x - 0.1, y + 0.5}, {x - 0.1, y - 0.5}}};
  }
};

bool passes_near(const msgs::Path& p, Vec2 q, double r) {
  for (uint32_t i = 0; i < p.count; ++i) {
    if (norm(position(p.poses[i]) - q) < r) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("A* on an open grid costs exactly the octile distance", "[planning][astar]") {
  const GridSpec g = grid(8, 12);
  Costmap cm(g, no_inflation());
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, at_cell(g, 0, 0), at_cell(g, 5, 9), path);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.grid_cost == Approx(0.05 * (5 * kSqrt2 + 4)).epsilon(1e-12));
  CHECK(r.grid_cells == 10);  // 9 moves
  // The smoothed path is the straight line.
  REQUIRE(path.count >= 2);
  CHECK(path.poses[0].x == Approx(0.025));
  CHECK(path.poses[path.count - 1].x == Approx(9.5 * 0.05));
  CHECK(path.poses[path.count - 1].y == Approx(5.5 * 0.05));
  CHECK(r.length == Approx(0.05 * std::hypot(9.0, 5.0)).epsilon(1e-9));
}

TEST_CASE("A* around a wall: hand-computed cost, no corner cutting", "[planning][astar]") {
  // 6 rows x 9 cols; column 4 blocked in rows 0..4: the only way is through (5, 4), entered and
  // left straight (diagonals past the wall's end would cut its corner): (0,0)->(5,3) costs
  // 3*sqrt2 + 2, (5,3)->(5,5) costs 2, (5,5)->(0,8) costs 3*sqrt2 + 2.
  const GridSpec g = grid(6, 9);
  Costmap cm(g, no_inflation());
  for (int r = 0; r <= 4; ++r) cm.set_static(r, 4, true);
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, at_cell(g, 0, 0), at_cell(g, 0, 8), path);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.grid_cost == Approx(0.05 * (6 * kSqrt2 + 6)).epsilon(1e-12));
  // The raw path goes through (5,3), (5,4), (5,5).
  bool through[3] = {false, false, false};
  for (uint32_t i = 0; i < planner.grid_path_size(); ++i) {
    const int c = planner.grid_path()[i];
    for (int k = 0; k < 3; ++k) through[k] = through[k] || c == 5 * 9 + 3 + k;
  }
  CHECK(through[0]);
  CHECK(through[1]);
  CHECK(through[2]);
  CHECK(path_passable(path, cm, planner.traversal()));
}

TEST_CASE("A* cost equals Dijkstra's on random inflated grids", "[planning][astar]") {
  std::mt19937 rng(42);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const GridSpec g = grid(40, 50);
    Costmap cm(g);  // default inflation: varied costs
    std::uniform_int_distribution<int> row(0, g.rows - 1), col(0, g.cols - 1), len(1, 12);
    for (int k = 0; k < 12; ++k) {
      const int r = row(rng), c = col(rng), l = len(rng);
      const bool horizontal = rng() % 2;
      for (int j = 0; j < l; ++j) cm.set_static(horizontal ? r : r + j, horizontal ? c + j : c, true);
    }
    cm.update(0.0);
    int s = -1, t = -1;
    for (int tries = 0; tries < 1000 && (s < 0 || t < 0); ++tries) {
      const int r = row(rng), c = col(rng);
      if (cm.cost(r, c) >= kLethal) continue;
      (s < 0 ? s : t) = r * g.cols + c;
    }
    REQUIRE(s >= 0);
    REQUIRE(t >= 0);
    GlobalPlanner planner(g);
    msgs::Path path;
    const PlanResult r = planner.plan(cm, at_cell(g, s / g.cols, s % g.cols), at_cell(g, t / g.cols, t % g.cols), path);
    const double ref = dijkstra(cm, planner.traversal(), s, t);
    if (std::isinf(ref)) {
      CHECK(r.status != PlanStatus::ok);
      continue;
    }
    ++compared;
    REQUIRE(r.status == PlanStatus::ok);
    CHECK(r.grid_cost == Approx(ref).epsilon(1e-9));
    // The reported cost is the raw path's own cost, and no raw cell is lethal.
    double own = 0.0;
    for (uint32_t i = 1; i < planner.grid_path_size(); ++i) {
      const int a = planner.grid_path()[i - 1], b = planner.grid_path()[i];
      const bool diag = (a / g.cols != b / g.cols) && (a % g.cols != b % g.cols);
      own += planner.traversal().cost_of(cm.cost(b / g.cols, b % g.cols), (diag ? kSqrt2 : 1.0) * g.resolution);
      CHECK(cm.cost(b / g.cols, b % g.cols) < kLethal);
    }
    CHECK(own == Approx(r.grid_cost).epsilon(1e-9));
    CHECK(path_passable(path, cm, planner.traversal()));
  }
  CHECK(compared >= 30);
}

TEST_CASE("the cost gradient keeps the path off the walls where there is room", "[planning][astar]") {
  // A 2 m wide corridor along x: the path runs near its centre line, not along a wall.
  const GridSpec g = grid(50, 120);
  Costmap cm(g);
  cm.add_static_segment({{0.0, 0.2}, {6.0, 0.2}});
  cm.add_static_segment({{0.0, 2.2}, {6.0, 2.2}});
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, {0.5, 0.7, 0.0}, {5.5, 0.7, 0.0}, path);
  REQUIRE(r.status == PlanStatus::ok);
  // Start and goal are 0.5 m from the lower wall (clearance 0.45-0.5: cost ~0); the whole path stays
  // at least the preferred radius away from both walls.
  for (uint32_t i = 0; i < path.count; ++i) {
    CHECK(cm.clearance_at(position(path.poses[i])) >= 0.45 - 0.05);
  }
}

TEST_CASE("a goal inside the inflation of a wall yields an approach point, not a refusal", "[planning][goal]") {
  // Room 4 x 3 m; the goal is 5 cm from the right wall (x = 4): lethal for the robot centre.
  const GridSpec g = grid(70, 90);
  Costmap cm(g);
  cm.add_static_segment({{0.2, 0.2}, {4.0, 0.2}});
  cm.add_static_segment({{4.0, 0.2}, {4.0, 3.2}});
  cm.add_static_segment({{4.0, 3.2}, {0.2, 3.2}});
  cm.add_static_segment({{0.2, 3.2}, {0.2, 0.2}});
  cm.update(0.0);
  const Pose2 goal{3.95, 1.7, 0.0};
  REQUIRE(cm.cost_at(position(goal)) >= kLethal);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, {1.0, 1.7, 0.0}, goal, path);
  REQUIRE(r.status == PlanStatus::approach);
  CHECK(to_path_status(r.status) == msgs::PathStatus::valid);
  REQUIRE(path.count >= 2);
  const Vec2 end = position(path.poses[path.count - 1]);
  CHECK(end.x == Approx(r.end.x));
  CHECK(end.y == Approx(r.end.y));
  CHECK(r.end.theta == Approx(goal.theta));
  // The nearest free cell along the approach: clearance just above 0.15 m, i.e. the cell whose
  // centre is 0.175 + 0.025 = ... from the wall's cell: x centre 3.775 (wall cell x in [4.0, 4.05)).
  CHECK(cm.cost_at(end) < kLethal);
  CHECK(end.x == Approx(3.825).margin(1e-9));
  CHECK(end.y == Approx(1.725).margin(0.051));
  CHECK(norm(end - position(goal)) <= planner.config().goal_region_radius);
  CHECK(path_passable(path, cm, planner.traversal()));
}

TEST_CASE("a goal on an obstacle: approach point next to it", "[planning][goal]") {
  const GridSpec g = grid(60, 60);
  Costmap cm(g);
  cm.mark_disc({1.5, 1.5}, 0.1, 100.0);  // a box where the goal is
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, {0.5, 0.5, 0.0}, {1.5, 1.5, 1.0}, path);
  REQUIRE(r.status == PlanStatus::approach);
  CHECK(norm(position(r.end) - Vec2{1.5, 1.5}) <= 0.3);
  CHECK(cm.cost_at(position(r.end)) < kLethal);
}

TEST_CASE("the approach point must see the goal: none through a wall", "[planning][goal]") {
  // Goal 5 cm behind a wall inside a closed box: the free cells outside the box within the goal
  // region do not see it, so: no route.
  const GridSpec g = grid(60, 60);
  Costmap cm(g);
  cm.add_static_segment({{1.0, 1.0}, {2.0, 1.0}});
  cm.add_static_segment({{2.0, 1.0}, {2.0, 2.0}});
  cm.add_static_segment({{2.0, 2.0}, {1.0, 2.0}});
  cm.add_static_segment({{1.0, 2.0}, {1.0, 1.0}});
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  path.count = 7;
  const PlanResult r = planner.plan(cm, {0.4, 0.4, 0.0}, {1.55, 1.5, 0.0}, path);
  CHECK(r.status == PlanStatus::no_route);
  CHECK(path.count == 0);
  CHECK(path.status == msgs::PathStatus::no_route);
  CHECK(to_path_status(r.status) == msgs::PathStatus::no_route);
}

TEST_CASE("no route: a free goal in a closed room", "[planning][goal]") {
  TwoDoorWorld w;
  w.cm.set_door_closed(w.lower, true);
  w.cm.set_door_closed(w.upper, true);
  w.cm.update(0.0);
  GlobalPlanner planner(w.spec);
  msgs::Path path;
  const PlanResult r = planner.plan(w.cm, {1.0, 3.0, 0.0}, {5.0, 3.0, 0.0}, path);
  CHECK(r.status == PlanStatus::no_route);
  CHECK(path.count == 0);
  // The search exhausted the left room only.
  CHECK(r.expansions > 1000);
  // Opening one door makes it plannable again (the caller keeps trying).
  w.cm.set_door_closed(w.upper, false);
  w.cm.update(0.0);
  CHECK(planner.plan(w.cm, {1.0, 3.0, 0.0}, {5.0, 3.0, 0.0}, path).status == PlanStatus::ok);
  CHECK(passes_near(path, {3.0, 5.0}, 0.3));
}

TEST_CASE("goal_blocked when no cell of the goal region is free", "[planning][goal]") {
  const GridSpec g = grid(80, 80);
  Costmap cm(g);
  cm.mark_disc({2.0, 2.0}, 0.8, 100.0);
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  CHECK(planner.plan(cm, {0.3, 0.3, 0.0}, {2.0, 2.0, 0.0}, path).status == PlanStatus::goal_blocked);
}

TEST_CASE("invalid inputs are reported, not planned", "[planning][goal]") {
  const GridSpec g = grid(20, 20);
  Costmap cm(g);
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  CHECK(planner.plan(cm, {0.5, 0.5, 0.0}, {5.0, 0.5, 0.0}, path).status == PlanStatus::invalid);
  CHECK(planner.plan(cm, {0.5, 0.5, 0.0}, {NAN, 0.5, 0.0}, path).status == PlanStatus::invalid);
  CHECK(to_path_status(PlanStatus::invalid) == msgs::PathStatus::goal_unreachable);
}

TEST_CASE("a start inside the lethal zone can still leave it", "[planning][goal]") {
  const GridSpec g = grid(60, 60);
  Costmap cm(g);
  cm.add_static_segment({{0.2, 0.2}, {0.2, 2.8}});
  cm.update(0.0);
  const Pose2 start{0.3, 1.5, 0.0};  // 10 cm from the wall
  REQUIRE(cm.cost_at(position(start)) == kLethal);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, start, {2.5, 1.5, 0.0}, path);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(planner.traversal().escape);
  CHECK(path.poses[0].x == Approx(0.3));
  CHECK(path_passable(path, cm, planner.traversal()));
}

TEST_CASE("door closed on the route: A* takes the other door", "[planning][replan]") {
  TwoDoorWorld w;
  GlobalPlanner planner(w.spec);
  msgs::Path path;
  const Pose2 start{1.0, 1.0, 0.0}, goal{5.0, 1.0, 0.0};
  REQUIRE(planner.plan(w.cm, start, goal, path).status == PlanStatus::ok);
  CHECK(passes_near(path, {3.0, 1.0}, 0.3));
  CHECK_FALSE(passes_near(path, {3.0, 5.0}, 0.5));
  w.cm.set_door_closed(w.lower, true);
  w.cm.update(0.0);
  const PlanResult r = planner.plan(w.cm, start, goal, path);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(passes_near(path, {3.0, 5.0}, 0.3));
  CHECK_FALSE(passes_near(path, {3.0, 1.0}, 0.5));
  CHECK(r.length > 8.0);  // 1 -> 5 -> 5: about 2 * 4 + 4 m
  CHECK(path_passable(path, w.cm, planner.traversal()));
}

TEST_CASE("paths stay within msgs::Path's 512 poses", "[planning][path]") {
  // A long serpentine: 20 m x 10 m, walls every metre with alternating gaps: > 150 m of path.
  const GridSpec g = grid(210, 410);
  Costmap cm(g);
  cm.add_static_segment({{0.0, 0.0}, {20.0, 0.0}});
  cm.add_static_segment({{0.0, 10.0}, {20.0, 10.0}});
  for (int k = 1; k < 20; ++k) {
    const double x = k * 1.0;
    if (k % 2)
      cm.add_static_segment({{x, 0.0}, {x, 9.0}});
    else
      cm.add_static_segment({{x, 1.0}, {x, 10.0}});
  }
  cm.update(0.0);
  GlobalPlanner planner(g);
  msgs::Path path;
  const PlanResult r = planner.plan(cm, {0.5, 5.0, 0.0}, {19.5, 5.0, 0.0}, path);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.length > 150.0);
  CHECK(path.count <= msgs::Path::kMaxPoses);
  CHECK(path.count > 300);
  CHECK(path_passable(path, cm, planner.traversal()));
  CHECK(path.poses[path.count - 1].x == Approx(19.5));
}
