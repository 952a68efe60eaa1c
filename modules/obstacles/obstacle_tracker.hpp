// The world model: scan points not explained by the known map (walls, cabinet sides, doors whether
// open or closed) are clustered, associated with tracks over time, filtered for velocity and
// classified static or dynamic; door states come from the same scan. Called once per scan by the
// node that owns it; all buffers are allocated at construction.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"
#include "msgs/obstacles.hpp"
#include "obstacles/clustering.hpp"
#include "obstacles/cv_filter.hpp"
#include "obstacles/distance_grid.hpp"
#include "obstacles/door_monitor.hpp"
#include "sensing/scan_points.hpp"

namespace pp::obstacles {

struct TrackerParams {
  // Map explanation.
  double map_tolerance = 0.10;     // m: a point this close to a wall, cabinet side or door is the map
  double grid_resolution = 0.025;  // m, of the precomputed distance field
  double grid_padding = 1.0;       // m around the map; points beyond are ignored
  // Clustering.
  double cluster_gap = 0.15;  // m between consecutive points of one cluster
  uint32_t min_cluster_points = 3;
  // Association and filtering.
  double gate = 0.5;                // m from the predicted centre (plus half the track's size)
  double measurement_noise = 0.03;  // m, std of a cluster centre
  double accel_noise = 1.0;         // m/s^2, std of the constant-velocity model
  double initial_speed_std = 1.0;   // m/s, velocity uncertainty of a new track
  // A track remembers the largest extent seen, so that when only the near face of an object is in
  // view its centre is still placed half a size behind that face (no false motion when the visible
  // faces change). Along an axis where the sensor is level with the object the extent is seen
  // whole and replaces the memory; along the others, when at least half the remembered size is in
  // view, the memory fades at this rate (m/s), so that a wrong merge of two objects does not stick.
  double size_shrink_rate = 0.02;
  // Classification (hysteresis).
  double dynamic_speed = 0.2;  // m/s: faster than this for dynamic_after_s -> dynamic
  double dynamic_after_s = 0.5;
  double static_speed = 0.1;  // m/s: slower than this for static_after_s -> static
  double static_after_s = 1.0;
  // Lifetime.
  double drop_after_s = 1.0;  // unseen this long: the track is dropped
  // ... unless it is dynamic and its predicted centre is where the laser cannot look (behind the
  // robot, beyond the beams' +-2 rad): a person the robot passed or turned away from is kept,
  // predicted at its last velocity, this long, so the robot keeps out of its way.
  double blind_keep_s = 3.0;
  // A point within this distance beyond a dynamic track's predicted half-diagonal belongs to that
  // track, even on a door's outline: a person walking through a doorway does not close the door.
  double track_claim = 0.10;        // m
  uint32_t publish_after_hits = 2;  // measurements before a track is published
  DoorParams doors;                 // doors.tolerance is set to map_tolerance
};

struct TrackerStats {
  uint32_t points = 0;      // points in the scan
  uint32_t outside = 0;     // beyond the map's grid (ignored)
  uint32_t explained = 0;   // on walls, cabinets or doors
  uint32_t clusters = 0;    // of unexplained points, with at least min_cluster_points
  uint32_t associated = 0;  // clusters matched to an existing track
  uint32_t cut = 0;         // of those, cut by the edge of the view (the track only predicted)
  uint32_t new_tracks = 0;
  uint32_t lost_clusters = 0;  // clusters that found no track slot or exceeded cluster capacity
  uint32_t tracks = 0;         // live tracks after the update
  uint32_t published = 0;
};

class ObstacleTracker {
 public:
  static constexpr uint32_t kMaxTracks = msgs::Obstacles::kMaxObstacles;

  ObstacleTracker(const map::Map& map, const TrackerParams& params = {});

  // pts: the scan's valid points in the robot frame; robot_pose_map: the robot pose the scan was
  // taken from. Fills out (map frame) with the published tracks.
  void update(int64_t t_ns, const sensing::ScanPoints& pts, const Pose2& robot_pose_map, msgs::Obstacles& out) noexcept;

  // Door state (index into map.doors) as last seen: closed when its outline was occupied by scan
  // points. An index out of range or a door never seen is not closed.
  bool door_closed(int door_index) const noexcept;
  DoorState door_state(int door_index) const noexcept;
  int door_count() const noexcept { return doors_.door_count(); }

  const TrackerStats& stats() const noexcept { return stats_; }
  const TrackerParams& params() const noexcept { return params_; }
  const DistanceGrid& grid() const noexcept { return grid_; }
  // Forgets every track and door state (e.g. after re-localization).
  void reset() noexcept;

 private:
  struct Track {
    bool live = false;
    uint32_t id = 0;
    CvFilter fx, fy;
    double size_x = 0.0, size_y = 0.0;  // remembered extent (the largest seen, shrinking slowly)
    int64_t filter_ns = 0;              // time the filters are at
    int64_t last_seen_ns = 0;
    uint32_t hits = 0;
    bool dynamic = false;
    double fast_s = 0.0;  // time continuously faster than dynamic_speed
    double slow_s = 0.0;  // time continuously slower than static_speed
  };
  struct Pair {
    float cost;
    uint16_t cluster;
    uint16_t track;
  };

  Vec2 measured_centre(const Cluster& c, const Track* t, Vec2 sensor) const noexcept;
  void start_track(const Cluster& c, int64_t t_ns, Vec2 sensor) noexcept;
  void correct_track(Track& t, const Cluster& c, int64_t t_ns, Vec2 sensor) noexcept;
  void classify(Track& t, double dt) const noexcept;
  // A cluster reaching the first or last beam is cut by the edge of the laser's view: its visible
  // part is not the object's extent, and its centre moves as the object leaves (or enters) the view.
  bool cut_by_view(const Cluster& c, uint32_t beams) const noexcept;
  // True when q lies on a live dynamic track predicted to t_ns (within track_claim).
  bool on_dynamic_track(Vec2 q, int64_t t_ns) const noexcept;

  TrackerParams params_;
  DistanceGrid grid_;
  DoorMonitor doors_;
  TrackerStats stats_;
  uint32_t next_id_ = 1;
  uint64_t seq_ = 0;
  Track tracks_[kMaxTracks];
  Vec2 points_[sensing::ScanPoints::kCapacity];           // unexplained points, map frame, scan order
  uint32_t point_beams_[sensing::ScanPoints::kCapacity];  // the beam of each of points_
  Clusters clusters_;
  int cluster_track_[Clusters::kCapacity];
  bool track_taken_[kMaxTracks];
  Pair pairs_[Clusters::kCapacity * kMaxTracks];
};

}  // namespace pp::obstacles
