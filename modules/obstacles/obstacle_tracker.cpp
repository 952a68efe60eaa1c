// The world model's tracker (see obstacle_tracker.hpp).
#include "obstacles/obstacle_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "core/robot.hpp"

namespace pp::obstacles {

namespace {

// Beams from either end of the scan within which a cluster counts as cut by the view's edge.
constexpr uint32_t kViewEdgeBeams = 2;

DoorParams door_params(const TrackerParams& p) {
  DoorParams d = p.doors;
  d.tolerance = p.map_tolerance;
  return d;
}

// The static map's distance field over the area of the whole map (doors included), padded.
DistanceGrid make_grid(const map::Map& map, const TrackerParams& p) {
  const std::vector<Segment> solid = map::static_segments(map);
  std::vector<Segment> all = solid;
  for (int i = 0; i < static_cast<int>(map.doors.size()); ++i) {
    const std::vector<Segment> d = map::door_segments(map, i);
    all.insert(all.end(), d.begin(), d.end());
  }
  Vec2 lo, hi;
  if (!segment_bounds(all, lo, hi)) return DistanceGrid{};
  const Vec2 pad{p.grid_padding, p.grid_padding};
  return DistanceGrid(solid, lo - pad, hi + pad, p.grid_resolution, p.map_tolerance + 2.0 * p.grid_resolution);
}

// Distance from p to the axis-aligned box around c.
double box_distance(Vec2 p, Vec2 c, double size_x, double size_y) noexcept {
  const double dx = std::fmax(0.0, std::fabs(p.x - c.x) - 0.5 * size_x);
  const double dy = std::fmax(0.0, std::fabs(p.y - c.y) - 0.5 * size_y);
  return std::hypot(dx, dy);
}

// Centre along one axis: when the visible extent is smaller than the remembered size and the sensor
// is outside the extent, the visible edge nearest to the sensor is the object's near face.
double complete_axis(double lo, double hi, double size, double sensor) noexcept {
  if (hi - lo >= size) return 0.5 * (lo + hi);
  if (sensor < lo) return lo + 0.5 * size;
  if (sensor > hi) return hi - 0.5 * size;
  return 0.5 * (lo + hi);
}

// The size along one axis after a measurement. With the sensor level with the object along this
// axis, the face towards it shows the whole extent. Otherwise the far side may be hidden and the
// measurement only bounds the size from below; a view showing less than half the remembered size
// (the near face only) says nothing about it, a larger one lets the memory fade towards it.
double remembered_size(double lo, double hi, double size, double shrink, double sensor) noexcept {
  const double seen = hi - lo;
  if (sensor >= lo && sensor <= hi) return seen;
  if (seen >= size) return seen;
  if (seen < 0.5 * size) return size;
  return std::fmax(seen, size - shrink);
}

}  // namespace

ObstacleTracker::ObstacleTracker(const map::Map& map, const TrackerParams& params)
    : params_(params), grid_(make_grid(map, params)), doors_(map, door_params(params)) {
  reset();
}

void ObstacleTracker::reset() noexcept {
  for (Track& t : tracks_) t = Track{};
  doors_.reset();
  stats_ = {};
}

bool ObstacleTracker::door_closed(int door_index) const noexcept {
  return doors_.state(door_index) == DoorState::kClosed;
}

DoorState ObstacleTracker::door_state(int door_index) const noexcept { return doors_.state(door_index); }

Vec2 ObstacleTracker::measured_centre(const Cluster& c, const Track* t, Vec2 sensor) const noexcept {
  if (t == nullptr) return c.box_centre();
  const double sx = std::fmax(t->size_x, c.extent_x()), sy = std::fmax(t->size_y, c.extent_y());
  return {complete_axis(c.min_x, c.max_x, sx, sensor.x), complete_axis(c.min_y, c.max_y, sy, sensor.y)};
}

void ObstacleTracker::start_track(const Cluster& c, int64_t t_ns, Vec2 sensor) noexcept {
  Track* slot = nullptr;
  for (Track& t : tracks_) {
    if (!t.live) {
      slot = &t;
      break;
    }
  }
  if (slot == nullptr) {
    ++stats_.lost_clusters;
    return;
  }
  Track& t = *slot;
  t = Track{};
  t.live = true;
  t.id = next_id_++;
  const Vec2 z = measured_centre(c, nullptr, sensor);
  const double r = params_.measurement_noise * params_.measurement_noise;
  const double v0 = params_.initial_speed_std * params_.initial_speed_std;
  t.fx.init(z.x, r, v0);
  t.fy.init(z.y, r, v0);
  t.size_x = c.extent_x();
  t.size_y = c.extent_y();
  t.filter_ns = t_ns;
  t.last_seen_ns = t_ns;
  t.hits = 1;
  ++stats_.new_tracks;
}

void ObstacleTracker::correct_track(Track& t, const Cluster& c, int64_t t_ns, Vec2 sensor) noexcept {
  const double since_seen = static_cast<double>(t_ns - t.last_seen_ns) * 1e-9;
  const double shrink = params_.size_shrink_rate * (since_seen > 0.0 ? since_seen : 0.0);
  t.size_x = remembered_size(c.min_x, c.max_x, t.size_x, shrink, sensor.x);
  t.size_y = remembered_size(c.min_y, c.max_y, t.size_y, shrink, sensor.y);
  const Vec2 z = measured_centre(c, &t, sensor);
  const double r = params_.measurement_noise * params_.measurement_noise;
  t.fx.update(z.x, r);
  t.fy.update(z.y, r);
  t.last_seen_ns = t_ns;
  ++t.hits;
  classify(t, since_seen);
}

void ObstacleTracker::classify(Track& t, double dt) const noexcept {
  if (!(dt > 0.0)) return;
  const double speed = std::hypot(t.fx.v, t.fy.v);
  t.fast_s = speed > params_.dynamic_speed ? t.fast_s + dt : 0.0;
  t.slow_s = speed < params_.static_speed ? t.slow_s + dt : 0.0;
  if (!t.dynamic && t.fast_s >= params_.dynamic_after_s) t.dynamic = true;
  if (t.dynamic && t.slow_s >= params_.static_after_s) t.dynamic = false;
}

bool ObstacleTracker::cut_by_view(const Cluster& c, uint32_t beams) const noexcept {
  if (c.count == 0 || beams == 0) return false;
  return point_beams_[c.first] <= kViewEdgeBeams || point_beams_[c.first + c.count - 1] + kViewEdgeBeams + 1 >= beams;
}

bool ObstacleTracker::on_dynamic_track(Vec2 q, int64_t t_ns) const noexcept {
  for (const Track& t : tracks_) {
    if (!t.live || !t.dynamic) continue;
    const double dt = static_cast<double>(t_ns - t.filter_ns) * 1e-9;
    const Vec2 c{t.fx.p + dt * t.fx.v, t.fy.p + dt * t.fy.v};
    if (norm(q - c) <= 0.5 * std::hypot(t.size_x, t.size_y) + params_.track_claim) return true;
  }
  return false;
}

// Long on purpose: one scan's tracking in order (points the map explains dropped, cluster, predict,
// associate, update, spawn, publish) over the same preallocated arrays; each step is a short loop.
// NOLINTNEXTLINE(readability-function-size)
void ObstacleTracker::update(int64_t t_ns, const sensing::ScanPoints& pts, const Pose2& robot_pose_map,
                             msgs::Obstacles& out) noexcept {
  stats_ = {};
  const uint32_t n_pts = pts.count < sensing::ScanPoints::kCapacity ? pts.count : sensing::ScanPoints::kCapacity;
  stats_.points = n_pts;
  const Vec2 sensor = position(robot_pose_map);
  const double tol = params_.map_tolerance;

  // Points the map explains are dropped; the rest keep their scan order for clustering.
  doors_.begin(sensor);
  uint32_t n = 0;
  const double rc = std::cos(robot_pose_map.theta), rs = std::sin(robot_pose_map.theta);
  for (uint32_t i = 0; i < n_pts; ++i) {
    const Vec2 p = pts.items[i].p;
    const Vec2 q{robot_pose_map.x + rc * p.x - rs * p.y, robot_pose_map.y + rs * p.x + rc * p.y};
    bool inside = false;
    const double d = grid_.distance(q, &inside);
    if (!inside) {
      ++stats_.outside;
      continue;
    }
    // Walls beyond a doorway say it is open (observe counts them too); a person in it says nothing.
    const bool on_door = !(d > tol && on_dynamic_track(q, t_ns)) && doors_.observe(q, d);
    if (d <= tol || on_door) {
      ++stats_.explained;
      continue;
    }
    point_beams_[n] = pts.items[i].beam;
    points_[n++] = q;
  }
  doors_.finish();
  cluster_points(points_, n, sensor, params_.cluster_gap, params_.min_cluster_points, clusters_);
  stats_.clusters = clusters_.count;
  stats_.lost_clusters = clusters_.dropped;

  // Predict every track to now; drop those unseen for too long.
  const double accel_var = params_.accel_noise * params_.accel_noise;
  for (Track& t : tracks_) {
    if (!t.live) continue;
    const double unseen = static_cast<double>(t_ns - t.last_seen_ns) * 1e-9;
    if (unseen > params_.drop_after_s) {
      // Out of the laser's view is no evidence of absence: a dynamic track there is kept longer.
      const Vec2 rel = rotate(Vec2{t.fx.p, t.fy.p} - sensor, -robot_pose_map.theta);
      const bool out_of_view = std::fabs(std::atan2(rel.y, rel.x)) > robot::kLaserAngleMax;
      if (!(t.dynamic && out_of_view && unseen <= params_.blind_keep_s)) {
        t.live = false;
        continue;
      }
    }
    const double dt = static_cast<double>(t_ns - t.filter_ns) * 1e-9;
    if (dt > 0.0) {
      t.fx.predict(dt, accel_var);
      t.fy.predict(dt, accel_var);
      t.filter_ns = t_ns;
    }
  }

  // Global nearest neighbour, greedily: the closest cluster-track pairs within the gate first.
  uint32_t n_pairs = 0;
  for (uint32_t c = 0; c < clusters_.count; ++c) {
    cluster_track_[c] = -1;
    const Vec2 centre = clusters_.items[c].box_centre();
    for (uint32_t k = 0; k < kMaxTracks; ++k) {
      const Track& t = tracks_[k];
      if (!t.live) continue;
      const double d = norm(centre - Vec2{t.fx.p, t.fy.p});
      if (d <= params_.gate + 0.5 * std::fmax(t.size_x, t.size_y))
        pairs_[n_pairs++] = {static_cast<float>(d), static_cast<uint16_t>(c), static_cast<uint16_t>(k)};
    }
  }
  std::sort(pairs_, pairs_ + n_pairs, [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
  for (bool& taken : track_taken_) taken = false;
  for (uint32_t i = 0; i < n_pairs; ++i) {
    const Pair& p = pairs_[i];
    if (cluster_track_[p.cluster] >= 0 || track_taken_[p.track]) continue;
    cluster_track_[p.cluster] = p.track;
    track_taken_[p.track] = true;
  }
  for (uint32_t c = 0; c < clusters_.count; ++c) {
    if (cluster_track_[c] >= 0) {
      Track& t = tracks_[cluster_track_[c]];
      // Cut by the view's edge, the object is still there but its visible part does not measure it:
      // the track is seen (kept) and goes on as predicted, its velocity and size those of the full
      // views (correcting it from the shrinking part made a box leaving the view "move" at up to
      // 0.5 m/s, dynamic, and the blind-side keep carried that phantom on for 3 s).
      if (cut_by_view(clusters_.items[c], pts.beams)) {
        t.last_seen_ns = t_ns;
        ++stats_.cut;
      } else {
        correct_track(t, clusters_.items[c], t_ns, sensor);
      }
      ++stats_.associated;
    } else {
      start_track(clusters_.items[c], t_ns, sensor);
    }
  }

  out.header.stamp_ns = t_ns;
  out.header.seq = ++seq_;
  out.count = 0;
  for (const Track& t : tracks_) {
    if (!t.live) continue;
    ++stats_.tracks;
    if (t.hits < params_.publish_after_hits || out.count == msgs::Obstacles::kMaxObstacles) continue;
    msgs::Obstacle& o = out.items[out.count++];
    o.id = t.id;
    o.x = t.fx.p;
    o.y = t.fy.p;
    o.length = t.size_x;
    o.width = t.size_y;
    o.vx = t.fx.v;
    o.vy = t.fy.v;
    o.distance = box_distance(sensor, {t.fx.p, t.fy.p}, t.size_x, t.size_y);
    o.dynamic = t.dynamic;
  }
  stats_.published = out.count;
}

}  // namespace pp::obstacles
