// Plane geometry shared by every module: points, poses, segments, angle wrapping.
// Frames: map (the JSON map), odom (wheel odometry, starts at 0,0,0), robot (x forward, y left).
#pragma once

#include <cmath>

namespace pp {

constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) noexcept {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) noexcept { return {s * a.x, s * a.y}; }
inline Vec2 operator*(Vec2 a, double s) noexcept { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) noexcept { return std::hypot(a.x, a.y); }
inline Vec2 rotate(Vec2 a, double theta) noexcept {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

// A pose: position and heading (counter-clockwise from the frame's x axis).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

inline Vec2 position(const Pose2& p) noexcept { return {p.x, p.y}; }
// a ⊕ b: b expressed in a's frame, returned in a's parent frame.
inline Pose2 compose(const Pose2& a, const Pose2& b) noexcept {
  const Vec2 t = rotate({b.x, b.y}, a.theta);
  return {a.x + t.x, a.y + t.y, wrap_angle(a.theta + b.theta)};
}
inline Pose2 inverse(const Pose2& a) noexcept {
  const Vec2 t = rotate({-a.x, -a.y}, -a.theta);
  return {t.x, t.y, wrap_angle(-a.theta)};
}
// The point p (in a's frame) in a's parent frame.
inline Vec2 transform(const Pose2& a, Vec2 p) noexcept { return position(a) + rotate(p, a.theta); }

struct Segment {
  Vec2 a;
  Vec2 b;
};

inline double length(const Segment& s) noexcept { return norm(s.b - s.a); }

// Distance from point p to segment s.
inline double distance(Vec2 p, const Segment& s) noexcept {
  const Vec2 d = s.b - s.a;
  const double l2 = dot(d, d);
  double t = l2 > 0.0 ? dot(p - s.a, d) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return norm(p - (s.a + t * d));
}

}  // namespace pp
