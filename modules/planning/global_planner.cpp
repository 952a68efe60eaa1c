// A* with an indexed binary heap (decrease-key), goal-region fallback, and path output.
#include "planning/global_planner.hpp"

#include <algorithm>
#include <cmath>

#include "planning/grid_line.hpp"

namespace pp::planning {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
}

const char* to_string(PlanStatus status) noexcept {
  switch (status) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::approach:
      return "approach";
    case PlanStatus::no_route:
      return "no_route";
    case PlanStatus::goal_blocked:
      return "goal_blocked";
    case PlanStatus::invalid:
      return "invalid";
  }
  return "?";
}

msgs::PathStatus to_path_status(PlanStatus status) noexcept {
  switch (status) {
    case PlanStatus::ok:
    case PlanStatus::approach:
      return msgs::PathStatus::valid;
    case PlanStatus::no_route:
      return msgs::PathStatus::no_route;
    case PlanStatus::goal_blocked:
    case PlanStatus::invalid:
      return msgs::PathStatus::goal_unreachable;
  }
  return msgs::PathStatus::none;
}

GlobalPlanner::GlobalPlanner(const GridSpec& spec, const PlannerConfig& config)
    : spec_(spec),
      config_(config),
      smoother_(static_cast<uint32_t>(spec.rows) * spec.cols + 2, msgs::Path::kMaxPoses, config.smoother) {
  const size_t n = static_cast<size_t>(spec.rows) * spec.cols;
  g_.assign(n, 0.0);
  f_.assign(n, 0.0);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
  heap_.assign(n, 0);
  heap_pos_.assign(n, -1);
  path_cells_.assign(n, 0);
  raw_points_.assign(n + 2, Vec2{});
  raw_costs_.assign(n + 2, 0.0);
  traversal_.cost_weight = config.cost_weight;
  const int reach = static_cast<int>(std::ceil(config.goal_region_radius / spec.resolution));
  const double r2 = (config.goal_region_radius / spec.resolution) * (config.goal_region_radius / spec.resolution);
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (dr * dr + dc * dc <= r2) region_.push_back({dr, dc});
    }
  }
  std::stable_sort(region_.begin(), region_.end(), [](const Offset& a, const Offset& b) {
    return a.dr * a.dr + a.dc * a.dc < b.dr * b.dr + b.dc * b.dc;
  });
}

bool GlobalPlanner::heap_less(int a, int b) const noexcept {
  if (f_[a] != f_[b]) return f_[a] < f_[b];
  return g_[a] > g_[b];  // ties: the deeper cell first, fewer expansions on open ground
}

void GlobalPlanner::sift_up(int pos) noexcept {
  const int cell = heap_[pos];
  while (pos > 0) {
    const int parent = (pos - 1) / 2;
    if (!heap_less(cell, heap_[parent])) break;
    heap_[pos] = heap_[parent];
    heap_pos_[heap_[pos]] = pos;
    pos = parent;
  }
  heap_[pos] = cell;
  heap_pos_[cell] = pos;
}

void GlobalPlanner::sift_down(int pos) noexcept {
  const int cell = heap_[pos];
  for (;;) {
    const int l = 2 * pos + 1;
    if (l >= heap_size_) break;
    int child = l;
    if (l + 1 < heap_size_ && heap_less(heap_[l + 1], heap_[l])) child = l + 1;
    if (!heap_less(heap_[child], cell)) break;
    heap_[pos] = heap_[child];
    heap_pos_[heap_[pos]] = pos;
    pos = child;
  }
  heap_[pos] = cell;
  heap_pos_[cell] = pos;
}

void GlobalPlanner::heap_push(int cell) noexcept {
  heap_[heap_size_] = cell;
  heap_pos_[cell] = heap_size_;
  ++heap_size_;
  sift_up(heap_size_ - 1);
}

void GlobalPlanner::heap_decrease(int cell) noexcept { sift_up(heap_pos_[cell]); }

int GlobalPlanner::heap_pop() noexcept {
  const int top = heap_[0];
  heap_pos_[top] = -1;
  --heap_size_;
  if (heap_size_ > 0) {
    heap_[0] = heap_[heap_size_];
    heap_pos_[heap_[0]] = 0;
    sift_down(0);
  }
  return top;
}

bool GlobalPlanner::search(const Costmap& cm, int start, int target, uint32_t& expansions) noexcept {
  static constexpr int kDr[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  static constexpr int kDc[8] = {1, -1, 0, 0, 1, -1, 1, -1};
  const int cols = spec_.cols, rows = spec_.rows;
  const double res = spec_.resolution;
  const uint8_t* cost = cm.cost_data();
  const int tr = target / cols, tc = target % cols;
  auto heuristic = [&](int r, int c) {
    const int dr = std::abs(r - tr), dc = std::abs(c - tc);
    const int lo = std::min(dr, dc), hi = std::max(dr, dc);
    return res * ((hi - lo) + kSqrt2 * lo);
  };
  const uint32_t gen = generation_;
  heap_size_ = 0;
  g_[start] = 0.0;
  f_[start] = heuristic(start / cols, start % cols);
  parent_[start] = -1;
  seen_[start] = gen;
  heap_push(start);
  expansions = 0;
  while (heap_size_ > 0) {
    const int u = heap_pop();
    closed_[u] = gen;
    if (u == target) return true;
    ++expansions;
    const int ur = u / cols, uc = u % cols;
    for (int k = 0; k < 8; ++k) {
      const int r = ur + kDr[k], c = uc + kDc[k];
      if (r < 0 || c < 0 || r >= rows || c >= cols) continue;
      const int v = r * cols + c;
      if (closed_[v] == gen) continue;
      const uint8_t kv = cost[v];
      if (!traversal_.passable(kv, r, c)) continue;
      const bool diagonal = k >= 4;
      if (diagonal) {  // no squeezing between two blocked cells that touch at a corner
        const int a = ur * cols + c, b = r * cols + uc;
        if (!traversal_.passable(cost[a], ur, c) || !traversal_.passable(cost[b], r, uc)) continue;
      }
      const double ng = g_[u] + traversal_.cost_of(kv, diagonal ? kSqrt2 * res : res);
      if (seen_[v] != gen) {
        seen_[v] = gen;
        g_[v] = ng;
        f_[v] = ng + heuristic(r, c);
        parent_[v] = u;
        heap_push(v);
      } else if (ng < g_[v]) {
        g_[v] = ng;
        f_[v] = ng + heuristic(r, c);
        parent_[v] = u;
        heap_decrease(v);
      }
    }
  }
  return false;
}

bool GlobalPlanner::sees_goal(const Costmap& cm, int row, int col, Vec2 goal, int goal_index) const noexcept {
  // The final approach drives straight from the approach point: no wall, cabinet or closed door
  // may stand between them (an obstacle on the goal itself is the controller's to handle).
  bool clear = true;
  trace_line(spec_, cell_centre(spec_, row, col), goal, [&](int r, int c, double) {
    if (!in_grid(spec_, r, c)) return true;
    if (cell_index(spec_, r, c) == goal_index) return true;
    if (cm.static_occupied(r, c)) {
      clear = false;
      return false;
    }
    return true;
  });
  return clear;
}

uint32_t GlobalPlanner::reconstruct(int end) noexcept {
  uint32_t n = 0;
  for (int c = end; c >= 0; c = parent_[c]) path_cells_[n++] = c;
  std::reverse(path_cells_.begin(), path_cells_.begin() + n);
  return n;
}

// An acceptable cell stands free and sees the goal. The search's target is the goal cell when the
// robot centre may stand there, else the nearest acceptable cell of the goal region; after a
// search that did not reach it (reached_only), the nearest acceptable one the search closed.
int GlobalPlanner::search_target(const Costmap& cm, Cell gc, Vec2 goal, int goal_index,
                                 bool reached_only) const noexcept {
  if (!reached_only && cm.cost(gc.row, gc.col) < kLethal) return goal_index;
  for (const Offset& o : region_) {
    const int r = gc.row + o.dr, c = gc.col + o.dc;
    if (!in_grid(spec_, r, c)) continue;
    const int i = cell_index(spec_, r, c);
    if (reached_only && closed_[i] != generation_) continue;
    if (cm.cost(r, c) < kLethal && sees_goal(cm, r, c, goal, goal_index)) return i;
  }
  return -1;
}

PlanResult GlobalPlanner::plan(const Costmap& cm, const Pose2& start, const Pose2& goal, msgs::Path& out) noexcept {
  PlanResult result;
  out.count = 0;
  path_size_ = 0;
  out.status = msgs::PathStatus::goal_unreachable;
  const bool finite = std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(goal.x) &&
                      std::isfinite(goal.y) && std::isfinite(goal.theta);
  const Cell sc = world_to_cell(spec_, position(start));
  const Cell gc = world_to_cell(spec_, position(goal));
  if (!finite || cm.rows() != spec_.rows || cm.cols() != spec_.cols || !in_grid(spec_, sc.row, sc.col) ||
      !in_grid(spec_, gc.row, gc.col)) {
    result.status = PlanStatus::invalid;
    return result;
  }
  if (++generation_ == 0) {  // wrapped: forget every stamp once every 2^32 plans
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  const int start_index = cell_index(spec_, sc.row, sc.col);
  const int goal_index = cell_index(spec_, gc.row, gc.col);
  traversal_.cost_weight = config_.cost_weight;
  traversal_.escape = cm.cost(sc.row, sc.col) >= kLethal;
  traversal_.start_row = sc.row;
  traversal_.start_col = sc.col;
  const double escape_cells = config_.start_escape_radius / spec_.resolution;
  traversal_.escape_cells_sq = static_cast<int>(escape_cells * escape_cells);

  const int target = search_target(cm, gc, position(goal), goal_index, false);
  if (target < 0) {
    result.status = PlanStatus::goal_blocked;
    return result;
  }
  uint32_t expansions = 0;
  // The search exhausted everything reachable: every closed cell has its optimal cost, so the
  // nearest reachable acceptable cell of the goal region can be read off directly.
  const int end =
      search(cm, start_index, target, expansions) ? target : search_target(cm, gc, position(goal), goal_index, true);
  result.expansions = expansions;
  if (end < 0) {
    result.status = PlanStatus::no_route;
    out.status = msgs::PathStatus::no_route;
    return result;
  }
  const bool exact = end == goal_index;
  result.status = exact ? PlanStatus::ok : PlanStatus::approach;
  path_size_ = reconstruct(end);
  result.grid_cells = path_size_;
  result.grid_cost = g_[end];
  const Vec2 end_point = exact ? position(goal) : cell_centre(spec_, end / spec_.cols, end % spec_.cols);
  result.length = write_path(cm, position(start), end_point, end, goal.theta, out);
  result.end = {end_point.x, end_point.y, wrap_angle(goal.theta)};
  return result;
}

double GlobalPlanner::write_path(const Costmap& cm, Vec2 start, Vec2 end_point, int end, double goal_theta,
                                 msgs::Path& out) noexcept {
  // Raw polyline: exact start, cell centres, exact goal (or the approach cell's centre).
  uint32_t n = 0;
  raw_points_[n] = start;
  raw_costs_[n++] = 0.0;
  for (uint32_t i = 1; i + 1 < path_size_; ++i) {
    const int c = path_cells_[i];
    raw_points_[n] = cell_centre(spec_, c / spec_.cols, c % spec_.cols);
    raw_costs_[n++] = g_[c];
  }
  raw_points_[n] = end_point;
  raw_costs_[n++] = g_[end];

  Vec2* pts = smoothed_;
  const uint32_t m = smoother_.smooth(cm, traversal_, raw_points_.data(), raw_costs_.data(), n, pts);
  double length = 0.0;
  for (uint32_t i = 0; i < m; ++i) {
    Pose2& p = out.poses[i];
    p.x = pts[i].x;
    p.y = pts[i].y;
    if (i + 1 < m) {
      const Vec2 d = pts[i + 1] - pts[i > 0 ? i - 1 : 0];
      p.theta = std::atan2(d.y, d.x);
      length += norm(pts[i + 1] - pts[i]);
    } else {
      p.theta = wrap_angle(goal_theta);
    }
  }
  out.count = m;
  out.status = msgs::PathStatus::valid;
  return length;
}

}  // namespace pp::planning
