// One Localizer::on_scan with a 1000-beam scan, on the localization tests' synthetic L-shaped room
// and on the shipped hospital map (JSON and its grid version): converged and moving (filter update
// + refinement), converged and still (refinement only), and unconverged with the full particle set.
#include <chrono>

#include "bench/module_cycles.hpp"
#include "bench/thread_cpu.hpp"
#include "sim_fixture.hpp"

namespace pp::bench {

namespace {

using namespace pp::loctest;

// start: inside the start area; step: the robot-frame move of the "moving" case, reversed every
// 60 scans so the robot stays in free space.
void run_map(const char* key, const map::Map& m, const World& world, Pose2 start, Pose2 step, std::size_t samples,
             Section& out) {
  localization::LocalizationParams p;
  const auto t0 = std::chrono::steady_clock::now();
  localization::Localizer loc(m, p);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  localization::Rng rng(99);
  msgs::LaserScan scan{};
  msgs::Odometry odom{};
  Pose2 truth = start, od{};
  const auto feed_odom = [&](const Pose2& d) {
    truth = compose(truth, d);
    od = compose(od, d);
    odom.x = od.x, odom.y = od.y, odom.theta = od.theta;
    loc.on_odometry(odom);
  };
  for (int k = 0; k < 60; ++k) {
    feed_odom({0.0, 0.0, 0.02});
    cast_scan(world, truth, 0.01, rng, scan);
    loc.on_scan(scan);
  }
  const bool converged_at_start = loc.estimate().converged;
  Timing moving, still, unconverged;
  moving.reserve(samples);
  still.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const double dir = (k / 60) % 2 == 0 ? 1.0 : -1.0;
    feed_odom({step.x * dir, step.y * dir, step.theta * dir});
    cast_scan(world, truth, 0.01, rng, scan);
    moving.measure([&] { loc.on_scan(scan); });
  }
  for (std::size_t k = 0; k < samples; ++k) {
    cast_scan(world, truth, 0.01, rng, scan);
    still.measure([&] { loc.on_scan(scan); });
  }
  const bool tracked = loc.estimate().converged;
  for (std::size_t k = 0; k < std::max<std::size_t>(samples / 4, 1); ++k) {
    loc.relocalize_global();
    cast_scan(world, truth, 0.01, rng, scan);
    unconverged.measure([&] { loc.on_scan(scan); });
  }
  const std::string k = key;
  out.series.push_back(
      make_series(k + "_moving", "localization update, " + k + ", converged and moving", std::move(moving.wall_us)));
  out.series.push_back(make_series(k + "_moving_cpu", "localization update, " + k + ", converged and moving",
                                   std::move(moving.cpu_us), "us", "cpu time"));
  out.series.push_back(
      make_series(k + "_still", "localization update, " + k + ", converged and still", std::move(still.wall_us)));
  out.series.push_back(
      make_series(k + "_unconverged", "localization update, " + k + ", not converged", std::move(unconverged.wall_us)));
  out.series.push_back(make_series(k + "_unconverged_cpu", "localization update, " + k + ", not converged",
                                   std::move(unconverged.cpu_us), "us", "cpu time"));
  out.info[k] = {{"field_rows", loc.field().rows()},
                 {"field_cols", loc.field().cols()},
                 {"field_built_ms", build_ms},
                 {"converged_after_60_scans", converged_at_start},
                 {"tracked_while_measured", tracked}};
  if (!converged_at_start) out.notes.push_back(k + ": not converged after 60 scans");
  if (!tracked) out.notes.push_back(k + ": lost track during the converged runs");
}

}  // namespace

Section run_localization_cycle(const ModuleOptions& o) {
  Section s;
  s.name = "localization";
  s.title = "localization: one Localizer::on_scan, 1000-beam scan";
  const map::Map room = make_test_map();
  run_map("l_room", room, world_from_map(room, true), {1.3, 1.45, 0.4}, {0.025, 0.0, 0.0}, o.samples, s);
  const auto hospital = map::load_map(o.hospital_map);
  if (hospital.ok()) {
    // Up and down the hallway from the start area.
    run_map("hospital", *hospital, world_from_map(*hospital, false), {3.25, -2.5, 1.5708}, {0.025, 0.0, 0.0}, o.samples,
            s);
  } else {
    s.notes.push_back("hospital map not loaded: " + hospital.error());
  }
  // The same hospital as a 0.025 m grid: the field is built from the outline of its cells.
  const auto grid = map::load_map(o.hospital_grid_map, o.hospital_grid_side);
  if (grid.ok()) {
    run_map("hospital_grid", *grid, world_from_map(*grid, false), {3.25, -2.5, 1.5708}, {0.025, 0.0, 0.0}, o.samples,
            s);
  } else {
    s.notes.push_back("hospital grid map not loaded: " + grid.error());
  }
  return s;
}

}  // namespace pp::bench
