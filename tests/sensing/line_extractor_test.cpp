// Split-and-merge line extraction on synthetic PICO scans: a rectangular room, a corner, collinear
// walls broken by a gap or an occluder, plus the total-least-squares fit itself.
#include "sensing/line_extractor.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "sensing/scan_interpreter.hpp"
#include "synthetic_scan.hpp"

using namespace pp;
using namespace pp::sensing;

namespace {

struct Expected {
  double r;
  double alpha;
};

// The (r, alpha) of the infinite line through a world segment, seen from `robot`.
Expected line_in_robot_frame(const Segment& s, const Pose2& robot) {
  const Pose2 inv = inverse(robot);
  const Vec2 a = transform(inv, s.a), b = transform(inv, s.b);
  const Vec2 d = b - a;
  Vec2 n{-d.y / norm(d), d.x / norm(d)};
  double r = dot(n, a);
  if (r < 0.0) {
    r = -r;
    n = -1.0 * n;
  }
  return {r, std::atan2(n.y, n.x)};
}

struct Extraction {
  std::unique_ptr<ScanPoints> points = std::make_unique<ScanPoints>();
  std::unique_ptr<Lines> lines = std::make_unique<Lines>();
};

Extraction extract(const std::vector<Segment>& world, const Pose2& robot, const LineParams& params = {},
                   double noise = 0.01, uint64_t seed = 1) {
  test::Noise rng(seed);
  const auto scan = std::make_unique<msgs::LaserScan>(test::make_scan(world, robot, noise, rng, 1));
  Extraction e;
  ScanInterpreter interp;
  REQUIRE(interp.interpret(*scan, *e.points).good);
  LineExtractor extractor(params);
  extractor.extract(*e.points, *e.lines);
  return e;
}

// Index of the extracted line closest to `x` in (r, alpha), or -1.
int find_line(const Lines& lines, Expected x, double tol_r, double tol_alpha) {
  for (uint32_t i = 0; i < lines.count; ++i) {
    if (std::fabs(lines.items[i].r - x.r) < tol_r && std::fabs(wrap_angle(lines.items[i].alpha - x.alpha)) < tol_alpha)
      return static_cast<int>(i);
  }
  return -1;
}

bool has_endpoint_near(const Line& l, Vec2 p, double tol) { return norm(l.a - p) < tol || norm(l.b - p) < tol; }

}  // namespace

TEST_CASE("total least squares recovers a line exactly, in both half planes", "[lines]") {
  for (const double alpha : {0.0, 0.7, kPi / 2, 2.5, -2.9, -kPi / 2}) {
    LineMoments m;
    const double r = 1.3;
    const Vec2 n{std::cos(alpha), std::sin(alpha)}, t{-n.y, n.x};
    for (int i = -10; i <= 10; ++i) m.add(r * n + (0.1 * i) * t);
    const LineFit f = fit_line(m);
    REQUIRE(f.ok);
    CHECK(f.r == Approx(r).margin(1e-9));
    CHECK(std::fabs(wrap_angle(f.alpha - alpha)) < 1e-9);
    CHECK(f.rms == Approx(0.0).margin(1e-7));
  }
  LineMoments one;
  one.add({1, 1});
  CHECK_FALSE(fit_line(one).ok);
  LineMoments same;
  same.add({1, 1});
  same.add({1, 1});
  CHECK_FALSE(fit_line(same).ok);
  // Pairs of points 0.01 above and below the line: rms 0.01.
  LineMoments noisy;
  for (int i = 0; i < 20; ++i) {
    noisy.add({0.1 * i, 2.01});
    noisy.add({0.1 * i, 1.99});
  }
  const LineFit nf = fit_line(noisy);
  CHECK(nf.r == Approx(2.0).margin(1e-9));
  CHECK(nf.alpha == Approx(kPi / 2).margin(1e-12));
  CHECK(nf.rms == Approx(0.01).margin(1e-9));
}

TEST_CASE("a rectangular room gives its four walls with corners as endpoints", "[lines]") {
  // Room [0, 4] x [0, 3]; from (0.5, 0.5) facing the far corner, all four walls are in view.
  const Vec2 c0{0, 0}, c1{4, 0}, c2{4, 3}, c3{0, 3};
  const std::vector<Segment> walls{{c0, c1}, {c1, c2}, {c2, c3}, {c3, c0}};
  const Pose2 robot{0.5, 0.5, std::atan2(2.5, 3.5)};
  const Extraction e = extract(walls, robot);
  REQUIRE(e.lines->count == 4);
  int found[4];
  for (int w = 0; w < 4; ++w) {
    found[w] = find_line(*e.lines, line_in_robot_frame(walls[w], robot), 0.005, 0.005);
    CHECK(found[w] >= 0);
  }
  REQUIRE((found[0] >= 0 && found[1] >= 0 && found[2] >= 0 && found[3] >= 0));
  // In scan order (clockwise to counter-clockwise): bottom, right, top, left wall.
  CHECK(found[0] == 0);
  CHECK(found[1] == 1);
  CHECK(found[2] == 2);
  CHECK(found[3] == 3);
  const Pose2 inv = inverse(robot);
  const Line& bottom = e.lines->items[found[0]];
  const Line& right = e.lines->items[found[1]];
  const Line& top = e.lines->items[found[2]];
  const Line& left = e.lines->items[found[3]];
  // The three corners in view end both their walls.
  CHECK(has_endpoint_near(bottom, transform(inv, c1), 0.03));
  CHECK(has_endpoint_near(right, transform(inv, c1), 0.03));
  CHECK(has_endpoint_near(right, transform(inv, c2), 0.03));
  CHECK(has_endpoint_near(top, transform(inv, c2), 0.03));
  CHECK(has_endpoint_near(top, transform(inv, c3), 0.03));
  CHECK(has_endpoint_near(left, transform(inv, c3), 0.03));
  // The fits are tight on +-1 cm noise, and the lengths match the walls where they are fully seen.
  for (uint32_t i = 0; i < 4; ++i) CHECK(e.lines->items[i].rms < 0.008);
  CHECK(right.length() == Approx(3.0).margin(0.04));
  CHECK(top.length() == Approx(4.0).margin(0.04));
  CHECK_FALSE(e.lines->truncated);
}

TEST_CASE("a corner gives two lines meeting at the corner", "[lines]") {
  const Vec2 corner{2.0, 1.0};
  const std::vector<Segment> walls{{{2.0, -3.0}, corner}, {corner, {-3.0, 1.0}}};
  const Pose2 robot{0.0, 0.0, 0.0};
  const Extraction e = extract(walls, robot);
  REQUIRE(e.lines->count == 2);
  const Line& a = e.lines->items[0];
  const Line& b = e.lines->items[1];
  CHECK(a.r == Approx(2.0).margin(0.005));
  CHECK(std::fabs(a.alpha) < 0.005);
  CHECK(b.r == Approx(1.0).margin(0.005));
  CHECK(b.alpha == Approx(kPi / 2).margin(0.005));
  CHECK(norm(a.b - corner) < 0.03);
  CHECK(norm(b.a - corner) < 0.03);
  CHECK(norm(a.a - Vec2{2.0, -3.0}) < 0.03);  // the far end of the first wall is in view too
}

TEST_CASE("two collinear walls with a gap merge into one line", "[lines]") {
  // The left end (-0.4, 1) is just inside the field of view (beam angles up to 2 rad).
  const std::vector<Segment> walls{{{-0.4, 1.0}, {0.8, 1.0}}, {{1.1, 1.0}, {3.0, 1.0}}};
  const Pose2 robot{0.0, 0.0, 0.0};
  LineParams no_merge;
  no_merge.merge_gap = 0.0;
  const Extraction separate = extract(walls, robot, no_merge);
  REQUIRE(separate.lines->count == 2);  // the gap breaks the run: without merging, two lines

  const Extraction merged = extract(walls, robot);  // default merge_gap 0.4 m covers the 0.3 m gap
  REQUIRE(merged.lines->count == 1);
  const Line& l = merged.lines->items[0];
  CHECK(l.r == Approx(1.0).margin(0.003));
  CHECK(l.alpha == Approx(kPi / 2).margin(0.003));
  // Spans both walls: from the far right end to the left end.
  CHECK(norm(l.a - Vec2{3.0, 1.0}) < 0.03);
  CHECK(norm(l.b - Vec2{-0.4, 1.0}) < 0.03);
  CHECK(l.points == separate.lines->items[0].points + separate.lines->items[1].points);

  // A 1 m gap (a doorway, an exit) is more than merge_gap: it stays two lines.
  const std::vector<Segment> far{{{-0.4, 1.0}, {0.5, 1.0}}, {{1.5, 1.0}, {3.0, 1.0}}};
  CHECK(extract(far, robot).lines->count == 2);
}

TEST_CASE("a wall split by an occluder in front merges back into one line", "[lines]") {
  std::vector<Segment> world{{{-3.0, 2.0}, {3.0, 2.0}}};
  test::append(world, test::box({0.0, 1.0}, 0.06, 0.06));  // a thin pole, shorter than min_length
  const Pose2 robot{0.0, 0.0, kPi / 2};                    // facing the wall
  LineParams no_merge;
  no_merge.merge_gap = 0.0;
  const Extraction separate = extract(world, robot, no_merge);
  REQUIRE(separate.lines->count == 2);

  const Extraction e = extract(world, robot);
  for (uint32_t i = 0; i < e.lines->count; ++i) {
    const Line& l = e.lines->items[i];
    UNSCOPED_INFO("line " << i << " r " << l.r << " alpha " << l.alpha << " a " << l.a.x << "," << l.a.y << " b "
                          << l.b.x << "," << l.b.y << " points " << l.points);
  }
  REQUIRE(e.lines->count == 1);
  const Line& l = e.lines->items[0];
  CHECK(l.r == Approx(2.0).margin(0.003));
  CHECK(std::fabs(l.alpha) < 0.003);              // robot frame: the wall is straight ahead
  CHECK(l.length() == Approx(6.0).margin(0.06));  // the end beams fall up to ~2.6 cm short of each end
}

TEST_CASE("points of a curved or cluttered scene make no long spurious lines", "[lines]") {
  // A circle of radius 1.5 around the robot, approximated by 200 segments: no straight piece of
  // 10 points deviates more than 3 cm from its chord, but merging must not join the ring.
  std::vector<Segment> ring;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * kPi * i / n, a1 = 2.0 * kPi * (i + 1) / n;
    ring.push_back({{1.5 * std::cos(a0), 1.5 * std::sin(a0)}, {1.5 * std::cos(a1), 1.5 * std::sin(a1)}});
  }
  const Extraction e = extract(ring, {0, 0, 0});
  for (uint32_t i = 0; i < e.lines->count; ++i) {
    CHECK(e.lines->items[i].length() < 1.0);
    CHECK(e.lines->items[i].rms <= 0.03);
  }
  CHECK(e.lines->count > 4);
}
