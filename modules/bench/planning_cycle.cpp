// Cross-map plans on the hospital map at 5 cm resolution (start area <-> every cabinet, and
// cabinet <-> cabinet), the A* worst case (every door closed, unreachable goals), one costmap
// update and one laser marking pass; on the JSON hospital and on its grid version (series keys
// prefixed grid_), so both are measured in the same run.
#include <chrono>
#include <cmath>

#include "bench/module_cycles.hpp"
#include "bench/thread_cpu.hpp"
#include "map/map.hpp"
#include "planning/costmap.hpp"
#include "planning/global_planner.hpp"

namespace pp::bench {

namespace {

// One map's series into s, keys and titles prefixed (empty for the JSON hospital). Long on
// purpose, as every benchmark runner here: set up, measure and report in the order they run.
// NOLINTNEXTLINE(readability-function-size)
void measure_map(const map::Map& m, const std::string& key, const std::string& label, const ModuleOptions& o,
                 Section& s) {
  using namespace pp::planning;
  const int reps = std::max(1, o.plan_repetitions);
  const auto t_build = std::chrono::steady_clock::now();
  Costmap cm(map::rasterize(m, 0.05, 0.5, false));
  for (int d = 0; d < static_cast<int>(m.doors.size()); ++d) cm.add_door(map::door_segments(m, d));
  cm.update(0.0);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_build).count();

  std::vector<Pose2> places;
  if (m.start_area) {
    Vec2 c;
    for (const Segment& side : m.start_area->sides) c = c + side.a;
    c = (1.0 / static_cast<double>(m.start_area->sides.size())) * c;
    places.push_back({c.x, c.y, 0.0});
  }
  for (const map::Cabinet& c : m.cabinets) places.push_back(c.target);

  GlobalPlanner planner(cm.spec());
  msgs::Path out;
  Timing all, longest;
  double max_len = 0.0;
  int statuses[5] = {0, 0, 0, 0, 0};
  for (std::size_t a = 0; a < places.size(); ++a) {
    for (std::size_t b = 0; b < places.size(); ++b) {
      if (a == b) continue;
      PlanResult r;
      Timing pair;
      for (int k = 0; k < reps; ++k) pair.measure([&] { r = planner.plan(cm, places[a], places[b], out); });
      ++statuses[static_cast<int>(r.status) % 5];
      all.wall_us.insert(all.wall_us.end(), pair.wall_us.begin(), pair.wall_us.end());
      all.cpu_us.insert(all.cpu_us.end(), pair.cpu_us.begin(), pair.cpu_us.end());
      if (r.length > max_len) {
        max_len = r.length;
        longest = pair;
      }
    }
  }
  Timing closed_t;
  {
    Costmap closed = cm;
    for (int d = 0; d < closed.door_count(); ++d) closed.set_door_closed(d, true);
    closed.update(0.0);
    for (std::size_t b = 1; b < places.size(); ++b) {
      for (int k = 0; k < reps; ++k) closed_t.measure([&] { planner.plan(closed, places[0], places[b], out); });
    }
  }
  Timing update_t, mark_t;
  for (int k = 0; k < reps * 10; ++k) update_t.measure([&] { cm.update(0.1 * k); });
  {
    msgs::LaserScan scan;
    scan.angle_min = -2.0;
    scan.angle_increment = 4.0 / 999.0;
    scan.range_min = 0.01f;
    scan.range_max = 10.0f;
    scan.count = 1000;
    for (uint32_t i = 0; i < 1000; ++i) scan.ranges[i] = 2.0f + 1.5f * std::sin(0.01f * static_cast<float>(i));
    if (!places.empty()) {
      for (int k = 0; k < reps * 10; ++k) mark_t.measure([&] { cm.mark_scan(places[0], scan, 0.1 * k); });
    }
  }
  auto ms = [](std::vector<double> us) {
    for (double& v : us) v /= 1000.0;
    return us;
  };
  s.series.push_back(
      make_series(key + "plan_all_pairs", "global plan, all place pairs" + label, ms(all.wall_us), "ms"));
  s.series.push_back(make_series(key + "plan_all_pairs_cpu", "global plan, all place pairs" + label, ms(all.cpu_us),
                                 "ms", "cpu time"));
  s.series.push_back(make_series(key + "plan_longest", "global plan, longest pair" + label, ms(longest.wall_us), "ms"));
  s.series.push_back(make_series(key + "plan_doors_closed", "global plan, every door closed (unreachable)" + label,
                                 ms(closed_t.wall_us), "ms"));
  s.series.push_back(make_series(key + "costmap_update", "costmap update" + label, ms(update_t.wall_us), "ms"));
  s.series.push_back(make_series(key + "mark_scan", "costmap mark_scan, 1000 beams" + label, ms(mark_t.wall_us), "ms"));
  s.info[key.empty() ? "json" : "grid"] = {{"map", m.source},
                                           {"cols", cm.cols()},
                                           {"rows", cm.rows()},
                                           {"costmap_built_ms", build_ms},
                                           {"places", places.size()},
                                           {"repetitions", reps},
                                           {"longest_path_m", max_len},
                                           {"status_counts",
                                            {{"ok", statuses[0]},
                                             {"approach", statuses[1]},
                                             {"no_route", statuses[2]},
                                             {"goal_blocked", statuses[3]},
                                             {"invalid", statuses[4]}}}};
}

}  // namespace

Section run_planning_cycle(const ModuleOptions& o) {
  Section s;
  s.name = "planning";
  s.title = "planning: global plans on the hospital map at 5 cm (JSON and grid)";
  auto json = map::load_map(o.hospital_map);
  if (json)
    measure_map(*json, "", "", o, s);
  else
    s.notes.push_back("planning not measured on the JSON hospital: " + json.error());
  auto grid = map::load_map(o.hospital_grid_map, o.hospital_grid_side);
  if (grid)
    measure_map(*grid, "grid_", ", grid map", o, s);
  else
    s.notes.push_back("planning not measured on the grid hospital: " + grid.error());
  return s;
}

}  // namespace pp::bench
