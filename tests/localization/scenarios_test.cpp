// Full runs on the synthetic L-shaped room: convergence from the start area with unknown heading,
// accuracy over a drive with drifting odometry, honesty of the converged flag, kidnapping, doors
// and unknown obstacles. The figures come from the simulated truth, not the filter's belief.
#include <catch2/catch.hpp>
#include <cstdio>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::loctest;

namespace {

const std::vector<Vec2> kTour = {{4.5, 1.4}, {5.0, 4.3}, {2.0, 4.2}, {1.8, 7.0}, {0.9, 3.0}, {3.0, 2.5}, {1.3, 1.3}};

struct RunResult {
  std::vector<Sample> samples;
  int converged_at = -1;  // first step with converged == true
};

// Rotates in place for `spin_steps`, then drives the tour (looping) until `total_steps`.
RunResult run(localization::Localizer& loc, Drive& drive, int spin_steps, int total_steps,
              const std::function<void(int, Drive&)>& event = nullptr) {
  RunResult r;
  size_t wp = 0;
  for (int k = 0; k < total_steps; ++k) {
    if (event) event(k, drive);
    Twist t;
    if (k < spin_steps) {
      t.w = 0.6;
    } else {
      if (norm(kTour[wp] - position(drive.truth())) < 0.1) wp = (wp + 1) % kTour.size();
      t = go_to(drive.truth(), kTour[wp], 0.4);
    }
    r.samples.push_back(drive.step(loc, t));
    if (r.converged_at < 0 && r.samples.back().estimate.converged) r.converged_at = k;
  }
  return r;
}

void report(const char* name, const RunResult& r, const Errors& e) {
  std::printf("[%s] converged_at=%d  after: rmse_xy=%.4f m rmse_theta=%.3f deg max_xy=%.4f m (n=%d)\n", name,
              r.converged_at, e.rmse_xy, e.rmse_theta * 180.0 / kPi, e.max_xy, e.count);
}

}  // namespace

TEST_CASE("converges from the start area with unknown heading and tracks a drive precisely") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  Drive drive(world_from_map(m, true), {1.3, 1.45, 2.5}, 0.015, -0.02, 0.01, 7);
  const RunResult r = run(loc, drive, 150, 150 + 1800);
  const Errors e = errors(r.samples, static_cast<size_t>(std::max(0, r.converged_at)));
  report("tour", r, e);
  REQUIRE(r.converged_at >= 0);
  CHECK(r.converged_at < 150);
  int converged_samples = 0;
  for (const Sample& s : r.samples) {
    if (!s.estimate.converged) continue;
    ++converged_samples;
    INFO("step " << s.step << " error " << s.error_xy);
    CHECK(s.error_xy < 0.15);
  }
  CHECK(converged_samples == static_cast<int>(r.samples.size()) - r.converged_at);
  CHECK(e.rmse_xy <= 0.03);
  CHECK(e.rmse_theta <= 1.0 * kPi / 180.0);
  CHECK(e.max_xy <= 0.10);
}

namespace {

// A 2 m teleport from the current truth to a free spot well clear of the walls (first direction
// of eight that fits), heading unchanged.
Pose2 kidnap_target(const localization::Localizer& loc, const Pose2& truth) {
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4.0;
    const Vec2 p{truth.x + 2.0 * std::cos(a), truth.y + 2.0 * std::sin(a)};
    const int c = loc.field().cell(p.x, p.y);
    if (c >= 0 && loc.field().is_free(p.x, p.y) && loc.field().distance_mm(c) > 400) return {p.x, p.y, truth.theta};
  }
  return truth;
}

// Checks the flag's honesty: every converged sample is within 0.15 m of the truth, except the
// samples in [skip_from, skip_to) (the detection window right after a kidnapping).
int dishonest_samples(const std::vector<Sample>& samples, int skip_from = -1, int skip_to = -1) {
  int bad = 0;
  for (const Sample& s : samples) {
    if (s.step >= skip_from && s.step < skip_to) continue;
    if (s.estimate.converged && s.error_xy >= 0.15) ++bad;
  }
  return bad;
}

}  // namespace

TEST_CASE("a 2 m kidnapping is detected and recovered within 10 s") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  Drive drive(world_from_map(m, true), {1.3, 1.45, 2.5}, 0.015, -0.02, 0.01, 11);
  const int kidnap_step = 600;
  Pose2 target{};
  const RunResult r = run(loc, drive, 150, kidnap_step + 600, [&](int k, Drive& d) {
    if (k == kidnap_step) {
      target = kidnap_target(loc, d.truth());
      d.teleport(target);
    }
  });
  REQUIRE(std::hypot(target.x - r.samples[kidnap_step - 1].truth.x, target.y - r.samples[kidnap_step - 1].truth.y) ==
          Approx(2.0).margin(0.05));
  REQUIRE(r.samples[kidnap_step - 1].estimate.converged);
  int lost_at = -1, recovered_at = -1;
  for (int k = kidnap_step; k < static_cast<int>(r.samples.size()); ++k) {
    const Sample& s = r.samples[static_cast<size_t>(k)];
    if (lost_at < 0 && !s.estimate.converged) lost_at = k;
    if (lost_at >= 0 && recovered_at < 0 && s.estimate.converged) recovered_at = k;
  }
  std::printf("[kidnap] lost detected after %d scans, converged again after %d scans (%.2f s), lost_events=%lu\n",
              lost_at - kidnap_step, recovered_at - kidnap_step, (recovered_at - kidnap_step) / 30.0,
              static_cast<unsigned long>(loc.stats().lost_events));
  REQUIRE(lost_at >= 0);
  CHECK(lost_at - kidnap_step <= 5);
  REQUIRE(recovered_at >= 0);
  CHECK(recovered_at - kidnap_step <= 300);
  CHECK(loc.stats().lost_events == 1);
  CHECK(dishonest_samples(r.samples, kidnap_step, lost_at) == 0);
  const Errors e = errors(r.samples, static_cast<size_t>(recovered_at));
  report("after kidnap", r, e);
  CHECK(e.rmse_xy <= 0.03);
  CHECK(e.max_xy <= 0.10);
}

TEST_CASE("an open door, unknown boxes and a walking person do not spoil localization") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  World base = world_from_map(m, false);  // door open: the closet is visible
  // Boxes beside the tour (not on it: the test driver does not avoid obstacles).
  add_box(base, 3.6, 2.0, 4.0, 2.4);
  add_box(base, 5.5, 2.8, 5.9, 3.2);
  add_box(base, 2.6, 6.0, 3.0, 6.4);
  Drive drive(base, {1.4, 1.2, -1.0}, -0.02, 0.015, -0.015, 13);
  const RunResult r = run(loc, drive, 150, 150 + 1800, [&](int k, Drive& d) {
    // A 0.4 m person walking along y = 0.5 between x = 2.5 and x = 5.5 at 0.5 m/s, beside the
    // tour's first leg.
    const double phase = std::fmod(k / 30.0 * 0.5, 6.0);
    const double x = phase < 3.0 ? 2.5 + phase : 8.5 - phase;
    d.world() = base;
    add_box(d.world(), x - 0.2, 0.3, x + 0.2, 0.7);
  });
  const Errors e = errors(r.samples, static_cast<size_t>(std::max(0, r.converged_at)));
  report("door open + obstacles", r, e);
  REQUIRE(r.converged_at >= 0);
  CHECK(r.converged_at < 150);
  CHECK(dishonest_samples(r.samples) == 0);
  CHECK(e.rmse_xy <= 0.03);
  CHECK(e.rmse_theta <= 1.0 * kPi / 180.0);
  CHECK(e.max_xy <= 0.10);
}

TEST_CASE("starting in front of a blank wall, the flag waits until the pose is known") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  p.seed = 5;
  localization::Localizer loc(m, p);
  // Facing the bottom-left corner from 0.9 m: the first scans see two walls only.
  Drive drive(world_from_map(m, true), {0.9, 0.9, -2.356}, 0.015, 0.015, 0.02, 17);
  const RunResult r = run(loc, drive, 150, 150 + 600);
  const Errors e = errors(r.samples, static_cast<size_t>(std::max(0, r.converged_at)));
  report("corner start", r, e);
  REQUIRE(r.converged_at >= 0);
  CHECK(r.converged_at < 150);
  CHECK(dishonest_samples(r.samples) == 0);
  CHECK(e.max_xy <= 0.10);
}

TEST_CASE("the same seed gives the same estimates") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer a(m, p), b(m, p);
  Drive da(world_from_map(m, true), {1.3, 1.45, 0.3}, 0.01, 0.01, 0.01, 3);
  Drive db(world_from_map(m, true), {1.3, 1.45, 0.3}, 0.01, 0.01, 0.01, 3);
  const RunResult ra = run(a, da, 60, 200), rb = run(b, db, 60, 200);
  for (size_t i = 0; i < ra.samples.size(); ++i) {
    REQUIRE(ra.samples[i].estimate.pose.x == rb.samples[i].estimate.pose.x);
    REQUIRE(ra.samples[i].estimate.pose.theta == rb.samples[i].estimate.pose.theta);
    REQUIRE(ra.samples[i].estimate.particles == rb.samples[i].estimate.particles);
  }
}

TEST_CASE("stress: nonsense scans (the robot driven through boxes) never yield a wrong converged pose") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  // Boxes on the tour and a person crossing it: while inside a box the scan says nothing true.
  World base = world_from_map(m, false);
  add_box(base, 3.0, 1.0, 3.4, 1.4);
  add_box(base, 4.6, 2.6, 5.0, 3.0);
  add_box(base, 1.2, 5.6, 1.6, 6.0);
  Drive drive(base, {1.4, 1.2, -1.0}, -0.02, 0.015, -0.015, 13);
  const RunResult r = run(loc, drive, 150, 150 + 3600, [&](int k, Drive& d) {
    const double phase = std::fmod(k / 30.0 * 0.5, 6.0);
    const double x = phase < 3.0 ? 1.0 + phase : 7.0 - phase;
    d.world() = base;
    add_box(d.world(), x - 0.2, 3.0, x + 0.2, 3.4);
  });
  int converged = 0, drops = 0;
  for (size_t k = 0; k < r.samples.size(); ++k) {
    converged += r.samples[k].estimate.converged ? 1 : 0;
    if (k > 0 && r.samples[k - 1].estimate.converged && !r.samples[k].estimate.converged) ++drops;
  }
  std::printf(
      "[stress] converged %.0f%% of the time, flag dropped %d times, lost %lu times, stuck restarts %lu, "
      "global switches %lu\n",
      100.0 * converged / r.samples.size(), drops, static_cast<unsigned long>(loc.stats().lost_events),
      static_cast<unsigned long>(loc.stats().stuck_restarts), static_cast<unsigned long>(loc.stats().global_switches));
  CHECK(dishonest_samples(r.samples) == 0);
  // The nonsense really bit: the flag dropped several times, and the track was given up at least
  // once (lost, or replaced by the global check's better pose; once a drive into a box ended in a
  // wrong track, since then the boxed-in scans no longer converge, so fewer losses follow).
  CHECK(drops >= 3);
  CHECK(loc.stats().lost_events + loc.stats().global_switches >= 1);
  CHECK(converged > static_cast<int>(r.samples.size()) / 2);
}

TEST_CASE("started outside the start area: the wrong prior is not believed, a global restart finds the pose") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  // Far from the start area (0.8..1.8, 0.8..1.8): no particle can be near the truth at first.
  Drive drive(world_from_map(m, true), {4.6, 3.0, 1.0}, 0.015, -0.02, 0.01, 23);
  const RunResult r = run(loc, drive, 300, 600);
  std::printf("[wrong prior] converged after %d scans, stuck restarts %lu\n", r.converged_at,
              static_cast<unsigned long>(loc.stats().stuck_restarts));
  CHECK(dishonest_samples(r.samples) == 0);
  CHECK(loc.stats().stuck_restarts >= 1);
  REQUIRE(r.converged_at >= 0);
  CHECK(r.converged_at < 300);
  CHECK(r.samples.back().estimate.converged);
  CHECK(r.samples.back().error_xy < 0.01);
}

TEST_CASE("a brief occlusion drops the flag, which returns without a global search") {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  localization::Localizer loc(m, p);
  const World base = world_from_map(m, true);
  Drive drive(base, {1.3, 1.4, 0.0}, 0.0, 0.0, 0.0, 29);
  std::vector<Sample> samples;
  for (int k = 0; k < 120; ++k) {
    // Scans 60..66: a 2 m wide board 0.3 m in front of the robot hides most of the view.
    drive.world() = base;
    if (k >= 60 && k < 67) add_box(drive.world(), 1.6, 0.4, 1.7, 2.4);
    samples.push_back(drive.step(loc, {}));
  }
  REQUIRE(samples[59].estimate.converged);
  bool dropped = false;
  for (int k = 60; k < 67; ++k) dropped = dropped || !samples[static_cast<size_t>(k)].estimate.converged;
  CHECK(dropped);
  CHECK(samples.back().estimate.converged);
  CHECK(samples.back().error_xy < 0.01);
  CHECK(loc.stats().lost_events == 0);
  CHECK(loc.stats().global_relocalizations == 0);
}
