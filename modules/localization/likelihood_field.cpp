// Construction of the likelihood field: exact distances near the segments (where precision
// matters for the refinement), OpenCV's distance transform beyond, and a flood fill from the
// start area for the free space.
#include "localization/likelihood_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace pp::localization {

namespace {

// Draws segments as 8-connected zero lines (a 4-connected flood fill cannot cross them).
void draw_segments(cv::Mat& image, const std::vector<Segment>& segments, double ox, double oy, double res) {
  constexpr int kShift = 4;
  for (const Segment& s : segments) {
    // Pixel centres sit at (col + 0.5) * res; cv::line works in pixel-centre coordinates.
    const cv::Point a(static_cast<int>(std::lround(((s.a.x - ox) / res - 0.5) * (1 << kShift))),
                      static_cast<int>(std::lround(((s.a.y - oy) / res - 0.5) * (1 << kShift))));
    const cv::Point b(static_cast<int>(std::lround(((s.b.x - ox) / res - 0.5) * (1 << kShift))),
                      static_cast<int>(std::lround(((s.b.y - oy) / res - 0.5) * (1 << kShift))));
    cv::line(image, a, b, cv::Scalar(0), 1, cv::LINE_8, kShift);
  }
}

}  // namespace

std::vector<Segment> all_door_segments(const map::Map& map) {
  std::vector<Segment> out;
  for (int i = 0; i < static_cast<int>(map.doors.size()); ++i) {
    const std::vector<Segment> d = map::door_segments(map, i);
    out.insert(out.end(), d.begin(), d.end());
  }
  return out;
}

// Long on purpose: the field's layers (walls raster and reachable space, the faces that can be hit,
// exact distances in the band, the transform beyond, free space) are built over the same raster and
// its temporaries, each from the one before; it runs once, at start-up.
// NOLINTNEXTLINE(readability-function-size)
LikelihoodField::LikelihoodField(const std::vector<Segment>& static_segments, const std::vector<Segment>& door_segments,
                                 const map::Bounds& bounds_in, const std::optional<map::Polygon>& start_area,
                                 const LocalizationParams& params)
    : resolution_(params.field_resolution), inv_resolution_(1.0 / params.field_resolution) {
  map::Bounds bounds = bounds_in;
  if (!(bounds.max_x > bounds.min_x && bounds.max_y > bounds.min_y)) {
    // Bounds not filled in (maps built in code): take them from the segments.
    bounds = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
              std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const std::vector<Segment>* list : {&static_segments, &door_segments}) {
      for (const Segment& s : *list) {
        for (const Vec2& p : {s.a, s.b}) {
          bounds.min_x = std::min(bounds.min_x, p.x);
          bounds.min_y = std::min(bounds.min_y, p.y);
          bounds.max_x = std::max(bounds.max_x, p.x);
          bounds.max_y = std::max(bounds.max_y, p.y);
        }
      }
    }
    if (static_segments.empty() && door_segments.empty()) bounds = {0.0, 0.0, 1.0, 1.0};
  }
  origin_x_ = bounds.min_x - params.field_padding;
  origin_y_ = bounds.min_y - params.field_padding;
  cols_ = static_cast<int>(std::ceil((bounds.max_x + params.field_padding - origin_x_) * inv_resolution_)) + 1;
  rows_ = static_cast<int>(std::ceil((bounds.max_y + params.field_padding - origin_y_) * inv_resolution_)) + 1;
  const size_t n = static_cast<size_t>(rows_) * static_cast<size_t>(cols_);

  // Static walls raster (doors may be open, so they neither block the flood fill nor the rays),
  // and the space reachable from the start area: 4-connected flood fill.
  cv::Mat static_img(rows_, cols_, CV_8U, cv::Scalar(255));
  draw_segments(static_img, static_segments, origin_x_, origin_y_, resolution_);
  wall_mask_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) wall_mask_[i] = static_img.data[i] == 0 ? 1 : 0;
  cv::Mat static_dist;
  cv::distanceTransform(static_img, static_dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  bool flooded = false;
  if (start_area && !start_area->sides.empty()) {
    Vec2 seed{0.0, 0.0};
    for (const Segment& s : start_area->sides) seed = seed + s.a;
    seed = (1.0 / static_cast<double>(start_area->sides.size())) * seed;
    const int seed_cell = cell(seed.x, seed.y);
    if (seed_cell >= 0 && static_img.data[seed_cell] == 255) {
      cv::floodFill(static_img, cv::Point(seed_cell % cols_, seed_cell / cols_), cv::Scalar(128), nullptr,
                    cv::Scalar(0), cv::Scalar(0), 4);
      flooded = true;
    }
  }

  // Only faces that border reachable space can ever be hit: the outer face of an outer wall, or
  // a cabinet side flush with a wall, would otherwise let a pose shifted by the wall's thickness
  // explain the scan as well as the true one.
  segments_.clear();
  const auto reachable = [&](Vec2 p) {
    const int c = cell(p.x, p.y);
    return c >= 0 && static_img.data[c] == 128;
  };
  const double offset = 3.0 * resolution_;
  for (const Segment& s : static_segments) {
    const double len = length(s);
    bool visible = !flooded;
    if (!visible && len > 0.0) {
      const Vec2 u = (1.0 / len) * (s.b - s.a);
      const Vec2 nrm{-u.y, u.x};
      const int samples = std::max(2, static_cast<int>(len / resolution_));
      for (int k = 0; k <= samples && !visible; ++k) {
        const Vec2 p = s.a + (len * k / samples) * u;
        visible = reachable(p + offset * nrm) || reachable(p - offset * nrm);
      }
    }
    if (visible) segments_.push_back(s);
  }
  visible_static_ = segments_.size();
  segments_.insert(segments_.end(), door_segments.begin(), door_segments.end());

  // Exact distances within the band, with the index of the nearest segment.
  std::vector<float> best(n, std::numeric_limits<float>::infinity());
  nearest_.assign(n, -1);
  const double band = params.field_band;
  for (size_t k = 0; k < segments_.size(); ++k) {
    const Segment& s = segments_[k];
    const int c0 =
        std::max(0, static_cast<int>(std::floor((std::min(s.a.x, s.b.x) - band - origin_x_) * inv_resolution_)));
    const int c1 =
        std::min(cols_ - 1, static_cast<int>(std::ceil((std::max(s.a.x, s.b.x) + band - origin_x_) * inv_resolution_)));
    const int r0 =
        std::max(0, static_cast<int>(std::floor((std::min(s.a.y, s.b.y) - band - origin_y_) * inv_resolution_)));
    const int r1 =
        std::min(rows_ - 1, static_cast<int>(std::ceil((std::max(s.a.y, s.b.y) + band - origin_y_) * inv_resolution_)));
    for (int r = r0; r <= r1; ++r) {
      const double y = origin_y_ + (r + 0.5) * resolution_;
      for (int c = c0; c <= c1; ++c) {
        const double x = origin_x_ + (c + 0.5) * resolution_;
        const double d = distance({x, y}, s);
        const size_t i = static_cast<size_t>(r) * cols_ + c;
        if (d <= band && d < best[i]) {
          best[i] = static_cast<float>(d);
          nearest_[i] = static_cast<int32_t>(k);
        }
      }
    }
  }

  // Beyond the band: OpenCV's (approximate) Euclidean distance transform of the rasterised faces.
  cv::Mat all_img(rows_, cols_, CV_8U, cv::Scalar(255));
  draw_segments(all_img, segments_, origin_x_, origin_y_, resolution_);
  cv::Mat all_dist;
  cv::distanceTransform(all_img, all_dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance_mm_.assign(n, kFarMm);
  for (int r = 0; r < rows_; ++r) {
    const float* row = all_dist.ptr<float>(r);
    for (int c = 0; c < cols_; ++c) {
      const size_t i = static_cast<size_t>(r) * cols_ + c;
      const double d = nearest_[i] >= 0 ? best[i] : std::max<double>(band, row[c] * resolution_);
      distance_mm_[i] = static_cast<uint16_t>(std::min<double>(kFarMm - 1, std::lround(d * 1000.0)));
    }
  }

  distance_coarse_.resize(n);
  for (size_t i = 0; i < n; ++i)
    distance_coarse_[i] = static_cast<uint8_t>(std::min<long>(255, std::lround(distance_mm_[i] / kCoarseStepMm)));

  // Free space: reachable and clear of static walls, within the map's bounds.
  free_mask_.assign(n, 0);
  const double clearance_px = params.free_clearance * inv_resolution_;
  for (int r = 0; r < rows_; ++r) {
    const double y = origin_y_ + (r + 0.5) * resolution_;
    if (y < bounds.min_y || y > bounds.max_y) continue;
    const uint8_t* img_row = static_img.ptr<uint8_t>(r);
    const float* dist_row = static_dist.ptr<float>(r);
    for (int c = 0; c < cols_; ++c) {
      const double x = origin_x_ + (c + 0.5) * resolution_;
      if (x < bounds.min_x || x > bounds.max_x) continue;
      const bool ok = flooded ? img_row[c] == 128 : img_row[c] != 0;
      if (ok && dist_row[c] >= clearance_px) {
        const size_t i = static_cast<size_t>(r) * cols_ + c;
        free_mask_[i] = 1;
        free_cells_.push_back(static_cast<int32_t>(i));
      }
    }
  }
}

int LikelihoodField::first_wall_cell(Vec2 from, Vec2 to) const noexcept {
  // Amanatides-Woo grid traversal in cell units.
  double fx = (from.x - origin_x_) * inv_resolution_, fy = (from.y - origin_y_) * inv_resolution_;
  const double tx = (to.x - origin_x_) * inv_resolution_, ty = (to.y - origin_y_) * inv_resolution_;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_)) return -1;
  int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
  const int ex = static_cast<int>(std::floor(tx)), ey = static_cast<int>(std::floor(ty));
  const double dx = tx - fx, dy = ty - fy;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double ddx = dx != 0.0 ? std::fabs(1.0 / dx) : inf, ddy = dy != 0.0 ? std::fabs(1.0 / dy) : inf;
  double nx = dx != 0.0 ? (sx > 0 ? (cx + 1 - fx) : (fx - cx)) * ddx : inf;
  double ny = dy != 0.0 ? (sy > 0 ? (cy + 1 - fy) : (fy - cy)) * ddy : inf;
  const int max_steps = std::abs(ex - cx) + std::abs(ey - cy) + 1;
  for (int step = 0; step <= max_steps; ++step) {
    if (cx < 0 || cy < 0 || cx >= cols_ || cy >= rows_) return -1;
    const int c = cy * cols_ + cx;
    if (wall_mask_[static_cast<size_t>(c)]) return c;
    if (cx == ex && cy == ey) return -1;
    if (nx < ny) {
      if (nx > 1.0) return -1;
      nx += ddx;
      cx += sx;
    } else {
      if (ny > 1.0) return -1;
      ny += ddy;
      cy += sy;
    }
  }
  return -1;
}

bool LikelihoodField::exact_distance(Vec2 p, double& dist, Vec2& closest) const noexcept {
  const int c = cell(p.x, p.y);
  if (c < 0) return false;
  const int32_t k = nearest_[static_cast<size_t>(c)];
  if (k < 0) return false;
  const Segment& s = segments_[static_cast<size_t>(k)];
  const Vec2 d = s.b - s.a;
  const double l2 = dot(d, d);
  double t = l2 > 0.0 ? dot(p - s.a, d) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  closest = s.a + t * d;
  const double ex = p.x - closest.x, ey = p.y - closest.y;
  dist = std::sqrt(ex * ex + ey * ey);
  return true;
}

}  // namespace pp::localization
