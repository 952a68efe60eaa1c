// The safety monitor: the only thing that decides what the base does. It takes the controller's request,
// clips it to the limits, stops it short of anything the laser sees or has seen (the 5 cm stop, in every
// direction: behind the robot, where the laser is blind, it remembers what it saw and moves only into
// space it has seen), and stops the robot when an input goes stale or wrong. Plain C++: a node feeds the inputs as they
// arrive and calls step() from the highest-priority thread. Every method is noexcept and allocation-free after
// construction.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "msgs/base_command.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/obstacles.hpp"
#include "msgs/odometry.hpp"
#include "msgs/safety_status.hpp"
#include "msgs/thread_health.hpp"
#include "safety/footprint_sweep.hpp"
#include "safety/frozen_scan.hpp"
#include "safety/miss_window.hpp"
#include "safety/odometry_history.hpp"
#include "safety/safety_params.hpp"
#include "safety/scan_points.hpp"
#include "safety/seen_space.hpp"
#include "sensing/scan_memory.hpp"

namespace pp::safety {

// Behind the robot the monitor goes by memory; what it has never seen there only stops backing up.
// Turning sweeps the rear corners over the turning circle, into space the laser may never have seen
// when the robot was just switched on: the robot must be placed with this disc clear (turning circle,
// min_clearance and memory_margin: 0.30 m with the shipped 0.06 m). Later that space has been seen on
// the way (or the body was there), and what was seen in it is remembered.
double start_turning_radius(const SafetyParams& params) noexcept;

class SafetyMonitor {
 public:
  // Allocates every buffer. Expects params within the ranges the configuration reader declares.
  explicit SafetyMonitor(const SafetyParams& params);

  // Inputs, stored as they arrive (raw sensor data, never the localization estimate).
  void on_scan(const msgs::LaserScan& scan) noexcept;
  void on_odometry(const msgs::Odometry& odometry) noexcept;
  void on_request(const msgs::BaseCommand& request) noexcept;
  void on_obstacles(const msgs::Obstacles& obstacles) noexcept;
  void on_health(const msgs::ThreadHealth& health) noexcept;

  // One decision at time now_ns (the clock of the message stamps): the command the base must obey, and
  // why, in status. Call it every cycle and after each new scan or request.
  msgs::BaseCommand step(int64_t now_ns, msgs::SafetyStatus& status) noexcept;

  // Takes what the latest good scan showed into the memory of the blind side, once odometry says where
  // it was taken (a grid traversal of the beams, the memory's contradiction test). step() calls it
  // first; it is public so that the benchmark can time it alone.
  void remember() noexcept;

  // Forgets latched faults (an operator's reset); they come back at once if their cause persists.
  void clear_latched() noexcept { latched_ = 0; }

  const SafetyParams& params() const noexcept { return params_; }

 private:
  static constexpr std::size_t kReasons = static_cast<std::size_t>(msgs::SafetyReason::deadline_misses) + 1;

  // A watched thread, as seen through its heartbeats. The heartbeats may come from a separate health
  // publisher that keeps sending for a stalled thread, so life is judged by its cycle count moving on.
  struct Watched {
    char name[kThreadNameSize] = {};
    bool seen = false;
    int64_t stamp_ns = 0;           // latest heartbeat
    int64_t progress_stamp_ns = 0;  // latest heartbeat whose cycle count had changed
    uint64_t cycles = 0;
    MissWindow misses;
  };

  // The factors by which each limit would scale the request (1: not limiting).
  struct RequestScales {
    double speed = 1.0;    // speed and turn-rate limits
    double dynamic = 1.0;  // dynamic obstacle near (or Obstacles stale)
    double unseen = 1.0;   // backing up into the laser's blind side
  };

  bool fresh(int64_t stamp_ns, int64_t now_ns, double max_age) const noexcept;
  uint32_t evaluate_faults(int64_t now_ns) noexcept;
  Twist limit_request(const Twist& request, int64_t now_ns, RequestScales& scales) const noexcept;
  Twist limit_acceleration(const Twist& target, double dt, bool fault, uint32_t& limits) const noexcept;
  Twist limit_clearance(const Twist& command, int64_t now_ns, uint32_t& limits, double& clearance) noexcept;
  SafeScale sweep(const Twist& command, const Pose2& start, const StopModel& stop) noexcept;
  // The blind side: gathers the remembered returns and the unseen cells behind the robot into the
  // sweep's point sets.
  void gather_obstacles(const Pose2& start, double reach) noexcept;

  SafetyParams params_;

  // Laser: the latest scan received, and the points of the latest one good enough to steer by.
  std::array<ScanPoints, 2> points_;
  int active_points_ = 0;
  bool have_points_ = false;
  bool have_scan_ = false;
  int64_t scan_stamp_ns_ = 0;
  uint64_t scan_seq_ = 0;
  bool scan_valid_ = false;
  bool scan_frozen_ = false;
  FrozenScanDetector frozen_;

  OdometryHistory odometry_;
  bool have_odometry_ = false;
  int64_t odometry_stamp_ns_ = 0;
  Pose2 odometry_pose_;
  bool odometry_jump_pending_ = false;

  // What the laser saw, in the odometry frame corrected across odometry jumps (the memory frame):
  // remembered returns (exact points) and the cells seen at all. A scan waits in pending_scan_ until
  // odometry says where it was taken.
  sensing::ScanMemory seen_returns_;
  SeenSpace seen_space_;
  Pose2 memory_from_odometry_;
  msgs::LaserScan pending_scan_;
  bool scan_pending_ = false;
  double blind_bearing_ = 2.0;  // rad: |bearing| beyond which the laser does not see

  bool have_request_ = false;
  bool request_valid_ = false;
  msgs::BaseCommand request_;

  bool have_obstacles_ = false;
  int64_t obstacles_stamp_ns_ = 0;
  bool dynamic_near_ = false;

  std::array<Watched, kMaxWatched> watched_{};
  std::size_t watched_count_ = 0;

  std::array<int64_t, kReasons> last_true_ns_{};
  std::array<bool, kReasons> ever_true_{};
  uint32_t latched_ = 0;

  Twist last_output_;
  int64_t last_step_ns_ = 0;
  bool have_step_ = false;
  uint64_t command_seq_ = 0;
  uint64_t status_seq_ = 0;

  // The sweep's point sets in the frame of the scan: what the scan sees (kept min_clearance away), and
  // behind the robot the remembered returns, then the centres of the cells never seen (kept
  // min_clearance + memory_margin away; the unseen ones only when backing up).
  std::vector<Vec2> scan_points_;
  std::size_t scan_count_ = 0;
  std::vector<Vec2> memory_points_;
  std::size_t returns_count_ = 0;
  std::size_t memory_count_ = 0;
  bool blind_overflow_ = false;  // more behind than the buffers hold: no motion
  std::vector<Vec2> scratch_points_;
  std::vector<double> scratch_thresholds_;
};

}  // namespace pp::safety
