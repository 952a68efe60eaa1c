// Footprint geometry: exact distances and overlap between the rectangle and segments, rectangles
// and discs, in the robot's frame and rotated.
#include "sim/shapes.hpp"

#include <catch2/catch.hpp>

using namespace pp;
using namespace pp::sim;

TEST_CASE("footprint to segment distance is exact", "[sim][shapes]") {
  const Pose2 origin{0.0, 0.0, 0.0};
  // A wall parallel to the front, 0.5 m ahead of it.
  CHECK(box_segment_distance(origin, kFootprint, {{0.6, -1.0}, {0.6, 1.0}}) == Approx(0.5).margin(1e-12));
  // A wall beside the robot (left side at y = 0.2).
  CHECK(box_segment_distance(origin, kFootprint, {{-1.0, 0.45}, {1.0, 0.45}}) == Approx(0.25).margin(1e-12));
  // Diagonal from the front-left corner (0.1, 0.2): a point 0.3, 0.4 away -> 0.5.
  CHECK(box_segment_distance(origin, kFootprint, {{0.4, 0.6}, {0.4, 0.6}}) == Approx(0.5).margin(1e-12));
  // A segment whose interior (not its ends) is nearest a corner.
  CHECK(box_segment_distance(origin, kFootprint, {{0.4, 0.0}, {0.0, 0.4}}) ==
        Approx(distance({0.1, 0.2}, Segment{{0.4, 0.0}, {0.0, 0.4}})).margin(1e-12));
  // Crossing and touching are 0 and overlap.
  CHECK(box_segment_distance(origin, kFootprint, {{0.0, -1.0}, {0.0, 1.0}}) == 0.0);
  CHECK(box_overlaps_segment(origin, kFootprint, {{0.1, -1.0}, {0.1, 1.0}}));
  CHECK_FALSE(box_overlaps_segment(origin, kFootprint, {{0.1001, -1.0}, {0.1001, 1.0}}));
  // Entirely inside.
  CHECK(box_overlaps_segment(origin, kFootprint, {{-0.05, 0.0}, {0.05, 0.1}}));
}

TEST_CASE("rotated footprint distances", "[sim][shapes]") {
  const Pose2 turned{1.0, 2.0, kPi / 2};  // robot x axis along map +y: front edge at y = 2.1
  CHECK(box_segment_distance(turned, kFootprint, {{0.0, 2.6}, {2.0, 2.6}}) == Approx(0.5).margin(1e-12));
  // Sides now at x = 1 +- 0.2.
  CHECK(box_segment_distance(turned, kFootprint, {{1.5, 0.0}, {1.5, 4.0}}) == Approx(0.3).margin(1e-12));
  const auto c = corners(turned, kFootprint);
  CHECK(c[0].x == Approx(1.2));  // (min_x, min_y) = (-0.1, -0.2) -> (1 + 0.2, 2 - 0.1)
  CHECK(c[0].y == Approx(1.9));
}

TEST_CASE("footprint to rectangle and disc", "[sim][shapes]") {
  const Pose2 origin{};
  const Rect box{{1.0, 0.0, 0.0}, 0.4, 0.4};  // x in [0.8, 1.2]
  CHECK(box_rect_distance(origin, kFootprint, box) == Approx(0.7).margin(1e-12));
  CHECK_FALSE(box_overlaps_rect(origin, kFootprint, box));
  const Rect touching{{0.3, 0.0, 0.0}, 0.4, 0.4};  // x in [0.1, 0.5]
  CHECK(box_overlaps_rect(origin, kFootprint, touching));
  CHECK(box_rect_distance(origin, kFootprint, touching) == 0.0);
  // A diamond whose corner points at the robot front: corner at x = 1 - 0.2*sqrt(2).
  const Rect diamond{{1.0, 0.0, kPi / 4}, 0.4, 0.4};
  CHECK(box_rect_distance(origin, kFootprint, diamond) == Approx(0.9 - 0.2 * std::sqrt(2.0)).margin(1e-12));
  const Disc person{{0.0, 1.0}, 0.2};
  CHECK(box_disc_distance(origin, kFootprint, person) == Approx(0.6).margin(1e-12));
  CHECK_FALSE(box_overlaps_disc(origin, kFootprint, person));
  CHECK(box_overlaps_disc(origin, kFootprint, Disc{{0.0, 0.35}, 0.15}));
}
