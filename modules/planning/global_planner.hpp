// Global planner: cost-aware 8-connected A* on the costmap, then shortcutting and smoothing into a
// bounded msgs::Path. A goal too close to walls (or on an obstacle) is not refused: the path ends
// at the nearest reachable free cell within the goal region (the approach point), from which the
// controller's final approach finishes the last centimetres. All buffers are sized at
// construction; plan() does not allocate.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "msgs/path.hpp"
#include "planning/costmap.hpp"
#include "planning/path_smoother.hpp"
#include "planning/traversal.hpp"

namespace pp::planning {

struct PlannerConfig {
  double cost_weight = 3.0;          // see Traversal::cost_weight
  double goal_region_radius = 0.6;   // m: approach points are searched this far from the goal
  double start_escape_radius = 0.4;  // m: lethal cells crossable when starting in one
  SmootherConfig smoother;
};

enum class PlanStatus : uint8_t {
  ok,            // path ends at the goal
  approach,      // path ends at the approach point (goal too close to something, or unreachable cell)
  no_route,      // nothing reachable near the goal: keep trying (doors may open, people move)
  goal_blocked,  // no free cell within the goal region at all
  invalid,       // start or goal outside the grid or not finite
};

const char* to_string(PlanStatus status) noexcept;
msgs::PathStatus to_path_status(PlanStatus status) noexcept;

struct PlanResult {
  PlanStatus status = PlanStatus::invalid;
  Pose2 end;                // last pose of the path: the goal, or the approach point (goal heading)
  double grid_cost = 0.0;   // cost of the raw A* path (m, weighted by Traversal::cost_of)
  double length = 0.0;      // m, of the smoothed path
  uint32_t grid_cells = 0;  // cells in the raw A* path
  uint32_t expansions = 0;  // cells expanded by A*
};

class GlobalPlanner {
 public:
  // Sized for grids of spec's rows and cols.
  explicit GlobalPlanner(const GridSpec& spec, const PlannerConfig& config = {});

  // Plans from start to goal (map frame) on costmap (same size as spec). Writes out.status,
  // out.count and out.poses (header and goal_id are the caller's); on failure out.count = 0.
  PlanResult plan(const Costmap& costmap, const Pose2& start, const Pose2& goal, msgs::Path& out) noexcept;

  // The raw A* path of the last successful plan: cell indices, start first.
  const int* grid_path() const noexcept { return path_cells_.data(); }
  uint32_t grid_path_size() const noexcept { return path_size_; }
  // The traversal rule of the last plan (escape region included).
  const Traversal& traversal() const noexcept { return traversal_; }
  const PlannerConfig& config() const noexcept { return config_; }

 private:
  struct Offset {
    int dr;
    int dc;
  };
  bool heap_less(int a, int b) const noexcept;
  void heap_push(int cell) noexcept;
  void heap_decrease(int cell) noexcept;
  int heap_pop() noexcept;
  void sift_up(int pos) noexcept;
  void sift_down(int pos) noexcept;
  bool search(const Costmap& cm, int start, int target, uint32_t& expansions) noexcept;
  bool sees_goal(const Costmap& cm, int row, int col, Vec2 goal, int goal_index) const noexcept;
  uint32_t reconstruct(int end) noexcept;
  int search_target(const Costmap& cm, Cell goal_cell, Vec2 goal, int goal_index, bool reached_only) const noexcept;
  // Smooths the cell path into out (headings along it, the goal's at the end); returns its length.
  double write_path(const Costmap& cm, Vec2 start, Vec2 end_point, int end, double goal_theta,
                    msgs::Path& out) noexcept;

  GridSpec spec_;
  PlannerConfig config_;
  Traversal traversal_;
  std::vector<double> g_;
  std::vector<double> f_;
  std::vector<int> parent_;
  std::vector<uint32_t> seen_;    // == generation_: g_ valid this plan
  std::vector<uint32_t> closed_;  // == generation_: expanded this plan
  std::vector<int> heap_;
  std::vector<int> heap_pos_;
  int heap_size_ = 0;
  uint32_t generation_ = 0;
  std::vector<Offset> region_;  // goal-region offsets, nearest first
  std::vector<int> path_cells_;
  uint32_t path_size_ = 0;
  std::vector<Vec2> raw_points_;
  std::vector<double> raw_costs_;
  PathSmoother smoother_;
  Vec2 smoothed_[msgs::Path::kMaxPoses];
};

}  // namespace pp::planning
