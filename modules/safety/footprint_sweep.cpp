// The footprint sweep: sampled along the exact constant-twist arc, refined by bisection, with the
// sample spacing chosen from the fastest relative motion of any nearby point so no point skips a margin.
#include "safety/footprint_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pp::safety {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxSamples = 1024;         // bounds the work of one sweep whatever the inputs
constexpr int kBisections = 14;           // refines the first violation to 1/16384 of a sample step
constexpr double kThresholdSlack = 1e-9;  // m: rounding, so the start pose itself is always clear

// A pose prepared for mapping many points into its frame.
struct Frame {
  double x, y, c, s;
  explicit Frame(const Pose2& p) noexcept : x(p.x), y(p.y), c(std::cos(p.theta)), s(std::sin(p.theta)) {}
  Vec2 local(Vec2 q) const noexcept {
    const double dx = q.x - x, dy = q.y - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
};

bool clear_at(const Footprint& fp, const Pose2& start, const Twist& twist, double u, const Vec2* points,
              const double* thresholds, std::size_t n) noexcept {
  const Frame frame(compose(start, pose_after(twist, u)));
  for (std::size_t i = 0; i < n; ++i) {
    if (signed_distance(fp, frame.local(points[i])) < thresholds[i]) return false;
  }
  return true;
}

}  // namespace

double signed_distance(const Footprint& fp, Vec2 p) noexcept {
  const double dx = std::max(fp.x_min - p.x, p.x - fp.x_max);
  const double dy = std::max(fp.y_min - p.y, p.y - fp.y_max);
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
  const double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0);
  return std::sqrt(ox * ox + oy * oy);
}

double circumradius(const Footprint& fp) noexcept {
  const double ax = std::max(std::fabs(fp.x_min), std::fabs(fp.x_max));
  const double ay = std::max(std::fabs(fp.y_min), std::fabs(fp.y_max));
  return std::sqrt(ax * ax + ay * ay);
}

Pose2 pose_after(const Twist& t, double time) noexcept {
  const double th = t.w * time;
  double a, b;  // sin(th)/w and (1 - cos(th))/w, with their series near w = 0
  if (std::fabs(th) < 1e-6) {
    a = time * (1.0 - th * th / 6.0);
    b = time * th * 0.5;
  } else {
    a = std::sin(th) / t.w;
    b = (1.0 - std::cos(th)) / t.w;
  }
  return {t.vx * a - t.vy * b, t.vx * b + t.vy * a, th};
}

double footprint_clearance(const Footprint& fp, const Pose2& pose, const Vec2* points, std::size_t n) noexcept {
  const Frame frame(pose);
  double best = kInf;
  for (std::size_t i = 0; i < n; ++i) best = std::min(best, signed_distance(fp, frame.local(points[i])));
  return best;
}

double safe_travel(const Footprint& fp, const Pose2& start, const Twist& twist, double u_max, const Vec2* points,
                   const double* thresholds, std::size_t n, double resolution) noexcept {
  if (!(u_max > 0.0)) return 0.0;
  if (n == 0) return u_max;
  const double speed = std::hypot(twist.vx, twist.vy);
  const double turn = std::fabs(twist.w);
  // A point's speed relative to the footprint is at most |v| + |w| * (its distance to the centre).
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, std::hypot(points[i].x - start.x, points[i].y - start.y));
  }
  const double relative_speed = speed + turn * (r_max + speed * u_max);
  if (!(relative_speed > 0.0)) return u_max;
  const double res = resolution > 0.0 ? resolution : 0.002;
  const int samples = static_cast<int>(std::min<double>(kMaxSamples, std::ceil(u_max * relative_speed / res)));
  const double du = u_max / std::max(samples, 1);
  double last_clear = 0.0;
  for (int k = 1; k <= std::max(samples, 1); ++k) {
    const double u = k == samples ? u_max : k * du;
    if (!clear_at(fp, start, twist, u, points, thresholds, n)) {
      double lo = last_clear, hi = u;
      for (int i = 0; i < kBisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        (clear_at(fp, start, twist, mid, points, thresholds, n) ? lo : hi) = mid;
      }
      return lo;
    }
    last_clear = u;
  }
  return u_max;
}

double escape_thresholds(const Footprint& fp, const Pose2& start, double min_clearance, const Vec2* points,
                         std::size_t n, double* thresholds) noexcept {
  const Frame frame(start);
  double clearance = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    thresholds[i] = signed_distance(fp, frame.local(points[i]));
    clearance = std::min(clearance, thresholds[i]);
  }
  const double floor = std::clamp(std::min(min_clearance, clearance), 0.0, std::max(min_clearance, 0.0));
  for (std::size_t i = 0; i < n; ++i) thresholds[i] = std::min(thresholds[i], floor) - kThresholdSlack;
  return clearance;
}

double stop_travel(const Twist& t, double s, const StopModel& stop) noexcept {
  const double b = std::max(std::hypot(t.vx, t.vy) / stop.brake_decel, std::fabs(t.w) / stop.angular_brake_decel);
  return s * stop.reaction_time + 0.5 * s * s * b;
}

double scale_for_travel(const Twist& t, double u, const StopModel& stop) noexcept {
  if (!(u > 0.0)) return 0.0;
  if (u >= stop_travel(t, 1.0, stop)) return 1.0;
  const double b = std::max(std::hypot(t.vx, t.vy) / stop.brake_decel, std::fabs(t.w) / stop.angular_brake_decel);
  const double r = stop.reaction_time;
  double s;
  if (b > 0.0) {
    // Root of b/2 s^2 + r s - u = 0, written to stay accurate when b * u << r^2.
    s = 2.0 * u / (r + std::sqrt(r * r + 2.0 * b * u));
  } else {
    s = r > 0.0 ? u / r : 1.0;
  }
  return std::clamp(s, 0.0, 1.0);
}

SafeScale largest_safe_scale(const Footprint& fp, const Pose2& start, const Twist& twist, const StopModel& stop,
                             double min_clearance, const Vec2* points, std::size_t n, double resolution,
                             const SweepScratch& scratch) noexcept {
  SafeScale out;
  if (scratch.capacity < n || scratch.points == nullptr || scratch.thresholds == nullptr) {
    out.scale = 0.0;
    out.clearance = footprint_clearance(fp, start, points, n);
    return out;
  }
  out.clearance = escape_thresholds(fp, start, min_clearance, points, n, scratch.thresholds);
  const double u_max = stop_travel(twist, 1.0, stop);
  if (!(u_max > 0.0)) return out;  // no motion
  // The swept footprint stays within the circumradius of the centre's path, which is at most
  // |v| * u_max long: nothing farther (plus the margin) can matter.
  const double reach =
      circumradius(fp) + std::hypot(twist.vx, twist.vy) * u_max + std::max(min_clearance, 0.0) + resolution;
  const double reach2 = reach * reach;
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = points[i].x - start.x, dy = points[i].y - start.y;
    if (dx * dx + dy * dy <= reach2) {
      scratch.points[m] = points[i];
      scratch.thresholds[m] = scratch.thresholds[i];  // m <= i: never overwrites an unread entry
      ++m;
    }
  }
  const double u = safe_travel(fp, start, twist, u_max, scratch.points, scratch.thresholds, m, resolution);
  out.scale = u >= u_max ? 1.0 : scale_for_travel(twist, u, stop);
  return out;
}

}  // namespace pp::safety
