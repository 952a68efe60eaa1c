// ControlNode: one local planner and recovery cycle per obstacle list (the last product of a scan,
// so a scan's request leaves as soon as it can), and one per period when none comes (the period is a
// deadline fallback, longer than a scan's: it re-issues from the newest data, or zero without it).
// The pose is read, not waited for: it also moves with every odometry sample, and waking on it ran
// the planner two or three times per scan with a step of a few microseconds, whose acceleration
// window and stopping check then held the robot back (recovery loops in the restart test). The
// robot moves toward a goal only while the pose estimate has converged; otherwise (and without a
// goal) it requests zero, which also keeps the safety monitor's request watchdog satisfied.
#include "nodes/control_node.hpp"

#include <limits>

#include "control/scan_points.hpp"
#include "msgs/topics.hpp"
#include "obstacles/dynamic_mask.hpp"
#include "sensing/blind_points.hpp"

namespace pp::nodes {

namespace {

msgs::NavState nav_state(control::LocalStatus s) {
  switch (s) {
    case control::LocalStatus::idle:
      return msgs::NavState::idle;
    case control::LocalStatus::following:
      return msgs::NavState::driving;
    case control::LocalStatus::final_approach:
      return msgs::NavState::final_approach;
    case control::LocalStatus::arrived:
      return msgs::NavState::arrived;
    case control::LocalStatus::blocked:
      return msgs::NavState::blocked;
  }
  return msgs::NavState::idle;
}

}  // namespace

ControlNode::ControlNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map, const ControlNodeConfig& config)
    : rt::Task(std::move(spec)),
      pose_(bus, topics::kPose),
      path_(bus, topics::kPath),
      goal_(bus, topics::kGoal),
      scan_(bus, topics::kSensingScan),
      obstacles_(bus, topics::kObstacles),
      mission_cmd_(bus, topics::kMissionCommand),
      cmd_pub_(bus, topics::kCommandRequest),
      status_pub_(bus, topics::kNavStatus),
      config_(config),
      statics_(map::static_segments(map)),
      local_(std::make_unique<control::LocalPlanner>(config.local)),
      recovery_(std::make_unique<control::RecoverySupervisor>(config.recovery)),
      memory_(std::make_unique<sensing::ScanMemory>()),
      masked_(std::make_unique<msgs::LaserScan>()),
      points_(control::LocalPlanner::kMaxPoints) {
  room_.step_speed = config.recovery.back_off_speed;
  room_.step_check = config.recovery.back_off_distance;
  room_.blind_angle = config.recovery.blind_angle;
  wake_on(obstacles_);
  period_as_fallback();
}

uint32_t ControlNode::gather_points(const Pose2& robot, const msgs::LaserScan& scan, double now_s) noexcept {
  if (scan.header.seq != remembered_seq_) {
    remembered_seq_ = scan.header.seq;
    // Not the people the tracker follows: their returns, kept, would stay behind the robot as
    // walls once they walked past (hospital_crowd seed 7 stood 40 s in the hallway, boxed in by
    // them). Their beams say nothing, so what they hide stays remembered. One that slows down is
    // remembered again: it may stop where it is (an actor pauses beside the robot).
    const msgs::Obstacles* people = obstacles_.latest();
    if (people != nullptr && people->count > 0) {
      *masked_ = scan;
      obstacles::mask_dynamic_beams(robot, *people, config_.people_margin, *masked_,
                                    std::numeric_limits<float>::quiet_NaN(), config_.people_speed);
      memory_->update(robot, *masked_, now_s);
    } else {
      memory_->update(robot, scan, now_s);
    }
  }
  uint32_t n = control::scan_to_points(scan, points_.data(), 1024);
  // Behind the robot the laser is blind: the map's walls and remembered returns stand in.
  const auto room = static_cast<uint32_t>(points_.size());
  sensing::append_blind_points(robot, sensing::BlindSector{}, statics_.data(), static_cast<uint32_t>(statics_.size()),
                               nullptr, 0, points_.data(), &n, room);
  memory_->append_blind(robot, sensing::BlindSector{}, points_.data(), &n, room);
  return n;
}

void ControlNode::publish(rt::Nanos now, const control::Twist& cmd, msgs::CommandSource source) noexcept {
  velocity_ = cmd;
  msgs::BaseCommand c{};
  c.header.stamp_ns = now;
  c.vx = cmd.vx;
  c.vy = cmd.vy;
  c.w = cmd.w;
  c.source = source;
  cmd_pub_.publish(c);
  status_.header.stamp_ns = now;
  status_pub_.publish(status_);
}

// Long on purpose: the node's cycle in its fixed order (inputs, the mission's own turns, no goal or
// pose, a new goal or path, the scan memory, planner, recovery, publish); the algorithms are the
// planner's and the supervisor's, this is only their wiring.
// NOLINTNEXTLINE(readability-function-size)
void ControlNode::step(rt::Nanos now) noexcept {
  const double dt = last_step_ > 0 ? rt::to_seconds(now - last_step_) : rt::to_seconds(spec().period);
  last_step_ = now;
  pose_.update();
  goal_.update();
  scan_.update();
  obstacles_.update();
  const bool new_path = path_.update();

  // The mission turning the robot itself (localizing, facing a cabinet, nudges).
  mission_cmd_.update();
  if (mission_cmd_.latest() != nullptr &&
      mission_cmd_.age(now) <= rt::from_seconds(config_.mission_command_max_age_s)) {
    const msgs::BaseCommand& m = *mission_cmd_.latest();
    control::Twist cmd{m.vx, m.vy, m.w};
    const msgs::PoseEstimate* pose = pose_.latest();
    if (scan_.latest() != nullptr) {
      // A turn beside a wall or a person: make room first (control/room_to_turn.hpp). Without a
      // trusted pose only the laser's points: the map's walls and the memory cannot be placed.
      const uint32_t n = pose != nullptr && pose->converged
                             ? gather_points(Pose2{pose->x, pose->y, pose->theta}, *scan_.latest(), rt::to_seconds(now))
                             : control::scan_to_points(*scan_.latest(), points_.data(), 1024);
      const control::ClearMotion clear{config_.recovery.footprint, config_.recovery.stop_clearance, points_.data(), n};
      cmd = control::room_to_turn(cmd, clear, room_);
    }
    publish(now, cmd, msgs::CommandSource::mission);
    return;
  }

  const msgs::PoseEstimate* pose = pose_.latest();
  const msgs::NavGoal* goal = goal_.latest();
  if (goal == nullptr || !goal->active || pose == nullptr || !pose->converged || scan_.latest() == nullptr) {
    status_.goal_id = goal ? goal->id : 0;
    status_.state = msgs::NavState::idle;
    publish(now, {}, msgs::CommandSource::control);
    return;
  }
  const double t = rt::to_seconds(now);
  if (goal->id != goal_id_) {
    goal_id_ = goal->id;
    local_->reset();
    local_->clear_path();
    recovery_->reset(t);
    path_count_ = 0;
    status_ = msgs::NavStatus{};
    status_.goal_id = goal_id_;
  }
  const msgs::Path* path = path_.latest();
  if (new_path && path != nullptr && path->goal_id == goal_id_) {
    local_->set_path(*path);
    ++path_seq_;
    path_count_ = path->count;
  }
  if (path == nullptr || path->goal_id != goal_id_ || path_count_ == 0) {
    // No route (yet): hold still and say so; the mission keeps asking.
    status_.state = path != nullptr && path->goal_id == goal_id_ && path->count == 0 ? msgs::NavState::no_route
                                                                                     : msgs::NavState::idle;
    publish(now, {}, msgs::CommandSource::control);
    return;
  }

  const Pose2 robot{pose->x, pose->y, pose->theta};
  control::LocalInput in;
  in.pose = robot;
  in.velocity = velocity_;
  in.goal = Pose2{goal->x, goal->y, goal->theta};
  in.point_count = gather_points(robot, *scan_.latest(), t);
  in.points = points_.data();
  in.obstacles = obstacles_.latest();
  in.dt = dt;
  const control::LocalOutput out = local_->step(in);

  control::RecoveryInput ri;
  ri.now_s = t;
  ri.pose = robot;
  ri.velocity = velocity_;
  ri.goal_id = goal_id_;
  ri.path_seq = static_cast<uint32_t>(path_seq_);
  ri.local = out;
  ri.points = points_.data();
  ri.point_count = in.point_count;
  const control::RecoveryOutput ro = recovery_->step(ri);

  status_.state = ro.failed                                                         ? msgs::NavState::blocked
                  : ro.level != control::RecoveryLevel::none && ro.override_command ? msgs::NavState::recovering
                                                                                    : nav_state(out.status);
  status_.distance_to_goal = out.distance_to_goal;
  status_.heading_error = out.heading_error;
  status_.recoveries = ro.recoveries;
  if (ro.clear_obstacles || ro.request_alternative) {
    ++status_.request_seq;
    status_.clear_obstacles = ro.clear_obstacles;
    status_.request_alternative = ro.request_alternative;
    status_.block_x = ro.block_point.x;
    status_.block_y = ro.block_point.y;
  }
  publish(now, ro.override_command ? ro.cmd : out.cmd,
          ro.override_command ? msgs::CommandSource::recovery : msgs::CommandSource::control);
}

}  // namespace pp::nodes
