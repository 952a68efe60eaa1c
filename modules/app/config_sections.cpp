// The module sections of the configuration. Ranges are what the modules accept; the robot's hard
// limits (0.5 m/s, 1.2 rad/s) are enforced in the "robot" section.
#include "app/config_sections.hpp"

#include <cstdio>
#include <string>

#include "core/geometry.hpp"
#include "core/robot.hpp"

namespace pp::app {
namespace {
uint32_t count(config::Node& n, const std::string& key, int64_t lo, int64_t hi) {
  return static_cast<uint32_t>(n.integer(key, lo, hi));
}
int small_int(config::Node& n, const std::string& key, int64_t lo, int64_t hi) {
  return static_cast<int>(n.integer(key, lo, hi));
}
// Records "key 'control.local.final_approach_max' must not be below control.local.final_approach_radius
// (0.45)" (the wording of the reader's own cross-checks).
void fail_order(config::Node& n, const std::string& key, const char* relation,
                const std::string& other, double other_value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", other_value);
  n.fail(key, std::string("must ") + relation + " " + n.key_path(other) + " (" + buf + ")");
}
}  // namespace
}  // namespace pp::app

namespace pp::safety {

void read_section(config::Node& n, SafetyParams& p) {
  p.max_brake = n.number("max_brake", 0.1, 10.0);
  p.max_angular_brake = n.number("max_angular_brake", 0.1, 30.0);
  p.dynamic_speed = n.number("dynamic_speed", 0.0, 0.3);
  p.dynamic_radius = n.number("dynamic_radius", 0.8, 5.0);
  p.obstacles_max_age = n.number("obstacles_max_age", 0.01, 10.0);
  p.min_clearance = n.number("min_clearance", 0.05, 0.5);
  p.scan_max_age = n.number("scan_max_age", 0.01, 1.0);
  p.odom_max_age = n.number("odom_max_age", 0.01, 1.0);
  p.command_max_age = n.number("command_max_age", 0.01, 1.0);
  p.heartbeat_max_age = n.number("heartbeat_max_age", 0.01, 10.0);
  p.max_deadline_misses = static_cast<uint32_t>(n.integer("max_deadline_misses", 0, 63));
  p.deadline_window = n.number("deadline_window", 0.01, 100.0);
  p.recovery_hold = n.number("recovery_hold", 0.0, 100.0);
  p.min_valid_fraction = n.number("min_valid_fraction", 0.001, 1.0);
  p.min_returns = static_cast<uint32_t>(n.integer("min_returns", 0, 1000));
  p.fault_brake = n.number("fault_brake", 0.1, 10.0);
  if (n.ok() && p.fault_brake < p.max_brake)
    app::fail_order(n, "fault_brake", "not be below", "max_brake", p.max_brake);
  p.fault_angular_brake = n.number("fault_angular_brake", 0.1, 30.0);
  if (n.ok() && p.fault_angular_brake < p.max_angular_brake)
    app::fail_order(n, "fault_angular_brake", "not be below", "max_angular_brake", p.max_angular_brake);
  p.max_unseen_speed = n.number("max_unseen_speed", 0.0, 0.5);
  p.self_hit_depth = n.number("self_hit_depth", 0.0, 0.1);
  p.compensate_motion = n.boolean("compensate_motion");
  p.actuation_delay = n.number("actuation_delay", 0.0, 0.5);
  p.rotate_when_blocked = n.boolean("rotate_when_blocked");
  p.max_sight_age = n.number("max_sight_age", 0.05, 5.0);
  if (n.ok() && p.max_sight_age < p.scan_max_age)
    app::fail_order(n, "max_sight_age", "not be below", "scan_max_age", p.scan_max_age);
  p.frozen_scan_limit = static_cast<uint32_t>(n.integer("frozen_scan_limit", 1, 1000));
  // At least the robot's limits, so that no commanded motion looks like a jump.
  p.odom_jump_speed = n.number("odom_jump_speed", robot::kMaxSpeed, 10.0);
  p.odom_jump_distance = n.number("odom_jump_distance", 0.0, 1.0);
  p.odom_jump_turn_rate = n.number("odom_jump_turn_rate", robot::kMaxTurnRate, 30.0);
  p.odom_jump_angle = n.number("odom_jump_angle", 0.0, 1.0);
}

}  // namespace pp::safety

namespace pp::sim {

void read_section(config::Node& n, SimParams& p) {
  p.max_linear_accel = n.number("max_linear_accel", 0.0, 100.0);
  p.max_angular_accel = n.number("max_angular_accel", 0.0, 100.0);
  p.dead_man_s = n.number("dead_man_s", 0.01, 10.0);
  p.keep_last_command = n.boolean("keep_last_command");
  p.range_noise_sigma = n.number("range_noise_sigma", 0.0, 0.1);
  const std::string nr = n.choice("no_return", {"zero", "infinity", "beyond_max"});
  p.no_return = nr == "zero" ? NoReturn::zero : nr == "infinity" ? NoReturn::infinity : NoReturn::beyond_max;
  p.wheel_factor_max = n.number("wheel_factor_max", 0.0, 0.1);
  p.wheel_factor_period_s = n.number("wheel_factor_period_s", 0.1, 1000.0);
  p.odom_noise_xy = n.number("odom_noise_xy", 0.0, 0.1);
  p.odom_noise_theta = n.number("odom_noise_theta", 0.0, 0.1);
  p.actor_pause_margin_m = n.number("actor_pause_margin_m", -1.0, 2.0);
  p.start_clearance_m = n.number("start_clearance_m", 0.0, 1.0);
  p.person_in_front_gap_m = n.number("person_in_front_gap_m", 0.0, 5.0);
  p.person_in_front_radius_m = n.number("person_in_front_radius_m", 0.05, 1.0);
  p.box_in_path_gap_m = n.number("box_in_path_gap_m", 0.0, 5.0);
  p.box_in_path_size_m = n.number("box_in_path_size_m", 0.05, 2.0);
}

}  // namespace pp::sim

namespace pp::localization {

void read_section(config::Node& n, LocalizationParams& p) {
  p.min_particles = static_cast<int>(n.integer("min_particles", 50, 100000));
  p.max_particles = static_cast<int>(n.integer("max_particles", 50, 100000));
  if (p.max_particles < p.min_particles) n.fail("max_particles", "must not be below min_particles");
  p.filter_beams = static_cast<int>(n.integer("filter_beams", 10, 1000));
  p.refine_beams = static_cast<int>(n.integer("refine_beams", 10, 1024));
  p.agreement_distance = n.number("agreement_distance", 0.005, 0.5);
  p.agreement_converged = n.number("agreement_converged", 0.05, 1.0);
  p.field_resolution = n.number("field_resolution", 0.005, 0.2);
  p.free_clearance = n.number("free_clearance", 0.0, 0.5);
  p.min_filter_beams = static_cast<int>(n.integer("min_filter_beams", 1, 1000));
  if (n.ok() && p.filter_beams < p.min_filter_beams)
    app::fail_order(n, "min_filter_beams", "not exceed", "filter_beams", p.filter_beams);
  p.max_beam_evaluations = static_cast<int>(n.integer("max_beam_evaluations", 1000, 100000000));
  if (n.ok() && p.max_beam_evaluations < static_cast<int64_t>(p.min_filter_beams) * p.min_particles) {
    n.fail("max_beam_evaluations", "must be at least min_filter_beams * min_particles (" +
                                       std::to_string(p.min_filter_beams * p.min_particles) + ")");
  }
  p.sigma_hit_min = n.number("sigma_hit_min", 0.005, 1.0);
  p.sigma_hit_max = n.number("sigma_hit_max", 0.005, 2.0);
  if (n.ok() && p.sigma_hit_max < p.sigma_hit_min)
    app::fail_order(n, "sigma_hit_max", "not be below", "sigma_hit_min", p.sigma_hit_min);
  p.alpha_xx = n.number("alpha_xx", 0.0, 1.0);
  p.alpha_xy = n.number("alpha_xy", 0.0, 1.0);
  p.alpha_xt = n.number("alpha_xt", 0.0, 1.0);
  p.alpha_tt = n.number("alpha_tt", 0.0, 1.0);
  p.alpha_tx = n.number("alpha_tx", 0.0, 1.0);
  p.jitter_xy = n.number("jitter_xy", 0.0, 0.2);
  p.jitter_theta = n.number("jitter_theta", 0.0, 0.2);
  p.update_min_translation = n.number("update_min_translation", 0.0, 1.0);
  p.update_min_rotation = n.number("update_min_rotation", 0.0, 1.0);
  p.refine_max_correction = n.number("refine_max_correction", 0.01, 5.0);
  p.agreement_lost = n.number("agreement_lost", 0.0, 1.0);
  if (n.ok() && p.agreement_lost >= p.agreement_converged)
    app::fail_order(n, "agreement_lost", "be below", "agreement_converged", p.agreement_converged);
  p.converged_spread_xy = n.number("converged_spread_xy", 0.005, 2.0);
  p.converged_spread_theta = n.number("converged_spread_theta", 0.005, 1.0);
  p.consistency_xy = n.number("consistency_xy", 0.01, 2.0);
  p.consistency_theta = n.number("consistency_theta", 0.01, 1.0);
  p.converge_count = static_cast<int>(n.integer("converge_count", 1, 1000));
  p.suspect_count = static_cast<int>(n.integer("suspect_count", 1, 1000));
  p.lost_count = static_cast<int>(n.integer("lost_count", 1, 10000));
  if (n.ok() && p.lost_count < p.suspect_count)
    app::fail_order(n, "lost_count", "not be below", "suspect_count", p.suspect_count);
  p.min_valid_beams = static_cast<int>(n.integer("min_valid_beams", 3, 1000));
  p.stuck_count = static_cast<int>(n.integer("stuck_count", 1, 10000));
  p.far_range = n.number("far_range", 0.1, 10.0);
  p.far_fraction_converged = n.number("far_fraction_converged", 0.0, 1.0);
  p.global_check = n.boolean("global_check");
  p.global_check_agreement = n.number("global_check_agreement", 0.5, 1.0);
  p.global_check_margin = n.number("global_check_margin", 0.0, 0.99);
  p.global_check_confirm = static_cast<int>(n.integer("global_check_confirm", 1, 1000));
}

}  // namespace pp::localization

namespace pp::mission {

void read_section(config::Node& n, EscapeConfig& p) {
  const std::string s = n.choice("strategy", {"gap", "wall-follow"});
  p.strategy = s == "gap" ? EscapeStrategy::gap : EscapeStrategy::wall_follow;
  p.max_speed = n.number("max_speed", 0.05, 0.5);
  p.corridor.stop_travel = n.number("stop_travel", 3.1, 10.0);
  p.max_turn = n.number("max_turn", 0.05, robot::kMaxTurnRate);
  p.search_turn_rate = n.number("search_turn_rate", 0.05, robot::kMaxTurnRate);
  p.search_angle = 2.0 * kPi + n.number("search_overlap", 0.0, kPi);
  p.search_timeout_s = n.number("search_timeout_s", 1.0, 300.0);
  p.relocate_speed = n.number("relocate_speed", 0.01, robot::kMaxSpeed);
  p.relocate_timeout_s = n.number("relocate_timeout_s", 1.0, 300.0);
  p.approach_speed = n.number("approach_speed", 0.01, robot::kMaxSpeed);
  p.pre_entrance = n.number("pre_entrance", 0.0, 3.0);
  p.approach_tolerance = n.number("approach_tolerance", 0.005, 0.5);
  p.approach_heading_tolerance = n.number("approach_heading_tolerance", 0.005, 0.5);
  p.approach_timeout_s = n.number("approach_timeout_s", 1.0, 600.0);
  p.openings.confirm_detections = app::small_int(n, "confirm_detections", 1, 100);
  p.openings.exit_depth = n.number("exit_depth", 0.3, 5.0);
  p.idle_limit_s = n.number("idle_limit_s", 1.0, 24.0);  // the rule: never 25 s without moving
  n.section("gap", p.gap);
  n.section("corridor", p.corridor);
  n.section("free_direction", p.free_direction);
  n.section("clearance", p.clearance);
  n.section("wall_follow", p.wall_follow);
}

void read_section(config::Node& n, GapParams& p) {
  p.min_width = n.number("min_width", 0.1, 3.0);
  p.max_width = n.number("max_width", 0.1, 5.0);
  if (n.ok() && p.max_width < p.min_width)
    app::fail_order(n, "max_width", "not be below", "min_width", p.min_width);
  p.collinear_angle = n.number("collinear_angle", 0.0, 1.0);
  p.collinear_offset = n.number("collinear_offset", 0.0, 1.0);
  p.min_depth = n.number("min_depth", 0.05, 5.0);
  p.min_free_beams = app::small_int(n, "min_free_beams", 1, 1000);
  p.min_free_fraction = n.number("min_free_fraction", 0.0, 1.0);
  p.occlusion_tolerance = n.number("occlusion_tolerance", 0.0, 1.0);
  p.min_piece_length = n.number("min_piece_length", 0.0, 3.0);
  p.corner_piece_length = n.number("corner_piece_length", 0.0, 5.0);
  p.perpendicular_tolerance = n.number("perpendicular_tolerance", 0.0, 1.0);
  p.on_line_tolerance = n.number("on_line_tolerance", 0.0, 0.5);
  p.edge_margin = n.number("edge_margin", 0.0, 1.0);
  p.side_margin = n.number("side_margin", 0.0, 1.0);
}

void read_section(config::Node& n, CorridorParams& p) {
  // stop_travel is escape.stop_travel (the rule's number, kept at the top of the section).
  p.speed = n.number("speed", 0.01, robot::kMaxSpeed);
  p.lateral_gain = n.number("lateral_gain", 0.0, 10.0);
  p.max_lateral = n.number("max_lateral", 0.0, robot::kMaxSpeed);
  p.heading_gain = n.number("heading_gain", 0.0, 10.0);
  p.max_turn = n.number("max_turn", 0.05, robot::kMaxTurnRate);
  p.sideways_below_width = n.number("sideways_below_width", 0.0, 3.0);
  p.min_travel = n.number("min_travel", 3.0, 10.0);
  if (n.ok() && p.min_travel > p.stop_travel) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", p.stop_travel);
    n.fail("min_travel", std::string("must not exceed escape.stop_travel (") + buf + ")");
  }
  p.correction_gain = n.number("correction_gain", 0.0, 1.0);
  p.front_stop = n.number("front_stop", 0.05, 2.0);
}

void read_section(config::Node& n, FreeDirectionParams& p) {
  p.radius = n.number("radius", robot::kHalfDiagonal, 1.0);
  p.lookahead = n.number("lookahead", 0.1, 5.0);
}

void read_section(config::Node& n, ClearanceParams& p) {
  p.slow_distance = n.number("slow_distance", 0.0, 1.0);
  p.stop_distance = n.number("stop_distance", robot::kMinClearance, 0.5);
  if (n.ok() && p.slow_distance < p.stop_distance)
    app::fail_order(n, "slow_distance", "not be below", "stop_distance", p.stop_distance);
  p.push_speed = n.number("push_speed", 0.0, 0.2);
}

void read_section(config::Node& n, WallFollowParams& p) {
  p.speed = n.number("speed", 0.01, robot::kMaxSpeed);
  p.wall_distance = n.number("wall_distance", 0.25, 2.0);
  p.detect_distance = n.number("detect_distance", 0.25, 3.0);
  p.front_half_cone = n.number("front_half_cone", 0.01, 1.5);
  p.side_half_cone = n.number("side_half_cone", 0.01, 1.5);
  p.exit_free_extra = n.number("exit_free_extra", 0.0, 5.0);
  p.exit_cone_beams = app::small_int(n, "exit_cone_beams", 1, 1000);
  p.exit_free_range = n.number("exit_free_range", 0.1, 10.0);
  p.corridor_max_width = n.number("corridor_max_width", 0.3, 5.0);
  p.turn_rate = n.number("turn_rate", 0.05, robot::kMaxTurnRate);
  p.max_turn_s = n.number("max_turn_s", 0.5, 60.0);
  p.find_wall_timeout_s = n.number("find_wall_timeout_s", 1.0, 600.0);
  p.max_pass_distance = n.number("max_pass_distance", 0.1, 10.0);
  p.follow_timeout_s = n.number("follow_timeout_s", 1.0, 600.0);
}

void read_section(config::Node& n, HospitalConfig& p) {
  const double turn = robot::kMaxTurnRate;
  p.converge_hold_s = n.number("converge_hold_s", 0.0, 30.0);
  p.localize_turn_rate = n.number("localize_turn_rate", 0.0, turn);
  p.localize_sweep_s = n.number("localize_sweep_s", 1.0, 300.0);
  p.localize_report_s = n.number("localize_report_s", 1.0, 3600.0);
  p.lost_debounce_s = n.number("lost_debounce_s", 0.0, 10.0);
  p.goal_tolerance_xy = n.number("goal_tolerance_xy", 0.005, 0.5);
  p.goal_tolerance_theta = n.number("goal_tolerance_theta", 0.005, 0.5);
  p.facing_tolerance = n.number("facing_tolerance", 0.01, 0.1745);
  p.settle_s = n.number("settle_s", 0.0, 60.0);
  p.turn_after_repositions = app::small_int(n, "turn_after_repositions", 0, 100);
  p.turn_gain = n.number("turn_gain", 0.1, 10.0);
  p.turn_rate = n.number("turn_rate", 0.01, turn);
  p.turn_timeout_s = n.number("turn_timeout_s", 0.5, 120.0);
  p.front_confirm_steps = app::small_int(n, "front_confirm_steps", 1, 100);
  p.front_window_s = n.number("front_window_s", 0.1, 60.0);
  p.max_nudges = app::small_int(n, "max_nudges", 0, 100);
  p.nudge_turn_rate = n.number("nudge_turn_rate", 0.01, turn);
  p.nudge_s = n.number("nudge_s", 0.01, 10.0);
  p.nudge_pause_s = n.number("nudge_pause_s", 0.0, 10.0);
  p.announce_hold_s = n.number("announce_hold_s", 0.0, 30.0);
  p.route_retry_s = n.number("route_retry_s", 0.1, 60.0);
  p.blocked_replan_s = n.number("blocked_replan_s", 0.5, 300.0);
  p.nav_timeout_s = n.number("nav_timeout_s", 1.0, 3600.0);
  p.idle_limit_s = n.number("idle_limit_s", 1.0, 24.0);  // the rule: never 25 s without moving
  p.idle_move_s = n.number("idle_move_s", 0.1, 10.0);
  p.idle_turn_rate = n.number("idle_turn_rate", 0.01, turn);
  p.still_distance = n.number("still_distance", 0.001, 1.0);
  p.still_angle = n.number("still_angle", 0.001, 1.0);
}

}  // namespace pp::mission

namespace pp::sensing {

void read_section(config::Node& n, ScanParams& p) {
  p.min_valid_fraction = n.number("min_valid_fraction", 0.001, 1.0);
  p.frozen_repeats = app::count(n, "frozen_repeats", 0, 100);
  p.angle_tolerance = n.number("angle_tolerance", 0.0, 0.01);
  p.increment_tolerance = n.number("increment_tolerance", 0.0, 1e-4);
  p.range_limit_tolerance = n.number("range_limit_tolerance", 0.0, 0.1);
}

void read_section(config::Node& n, OdometryParams& p) {
  p.max_speed = n.number("max_speed", 0.05, 5.0);
  p.max_turn = n.number("max_turn", 0.05, 10.0);
  p.margin = n.number("margin", 1.0, 10.0);
  p.position_slack = n.number("position_slack", 0.0, 0.1);
  p.angle_slack = n.number("angle_slack", 0.0, 0.1);
}

}  // namespace pp::sensing

namespace pp::obstacles {

void read_section(config::Node& n, DoorParams& p) {
  p.min_hits = app::count(n, "min_hits", 1, 1000);
  p.min_passes = app::count(n, "min_passes", 1, 1000);
  p.end_margin = n.number("end_margin", 0.0, 0.5);
}

void read_section(config::Node& n, TrackerParams& p) {
  p.map_tolerance = n.number("map_tolerance", 0.01, 0.5);
  p.grid_resolution = n.number("grid_resolution", 0.005, 0.2);
  p.grid_padding = n.number("grid_padding", 0.0, 10.0);
  p.cluster_gap = n.number("cluster_gap", 0.01, 1.0);
  p.min_cluster_points = app::count(n, "min_cluster_points", 1, 1000);
  p.gate = n.number("gate", 0.05, 5.0);
  p.measurement_noise = n.number("measurement_noise", 0.001, 1.0);
  p.accel_noise = n.number("accel_noise", 0.01, 20.0);
  p.initial_speed_std = n.number("initial_speed_std", 0.01, 10.0);
  p.size_shrink_rate = n.number("size_shrink_rate", 0.0, 1.0);
  p.dynamic_speed = n.number("dynamic_speed", 0.01, 2.0);
  p.dynamic_after_s = n.number("dynamic_after_s", 0.0, 10.0);
  p.static_speed = n.number("static_speed", 0.0, 2.0);
  if (n.ok() && p.static_speed >= p.dynamic_speed)
    app::fail_order(n, "static_speed", "be below", "dynamic_speed", p.dynamic_speed);
  p.static_after_s = n.number("static_after_s", 0.0, 10.0);
  p.drop_after_s = n.number("drop_after_s", 0.05, 10.0);
  p.publish_after_hits = app::count(n, "publish_after_hits", 1, 100);
  n.section("doors", p.doors);
}

}  // namespace pp::obstacles

namespace pp::planning {

void read_section(config::Node& n, CostmapConfig& p) {
  p.lethal_radius = n.number("lethal_radius", 0.10, 1.0);
  p.circumscribed_radius = n.number("circumscribed_radius", 0.10, 1.5);
  if (n.ok() && p.circumscribed_radius < p.lethal_radius)
    app::fail_order(n, "circumscribed_radius", "not be below", "lethal_radius", p.lethal_radius);
  p.preferred_radius = n.number("preferred_radius", 0.10, 3.0);
  if (n.ok() && p.preferred_radius < p.circumscribed_radius)
    app::fail_order(n, "preferred_radius", "not be below", "circumscribed_radius", p.circumscribed_radius);
  p.obstacle_decay_s = n.number("obstacle_decay_s", 0.1, 3600.0);
  p.tracked_decay_s = n.number("tracked_decay_s", 0.05, 60.0);
  p.mark_dynamic = n.boolean("mark_dynamic");
  p.mark_range = n.number("mark_range", 0.1, 10.0);
  p.clear_range = n.number("clear_range", 0.1, 10.0);
  p.clear_on_no_return = n.boolean("clear_on_no_return");
  p.static_explained_radius = n.number("static_explained_radius", 0.0, 0.5);
  p.infer_doors = n.boolean("infer_doors");
  p.door_min_beams = app::small_int(n, "door_min_beams", 1, 1000);
}

void read_section(config::Node& n, PlannerConfig& p) {
  p.cost_weight = n.number("cost_weight", 0.0, 100.0);
  p.goal_region_radius = n.number("goal_region_radius", 0.0, 3.0);
  p.start_escape_radius = n.number("start_escape_radius", 0.0, 2.0);
  p.smoother.spacing = n.number("path_spacing", 0.02, 1.0);
}

}  // namespace pp::planning

namespace pp::control {

void read_section(config::Node& n, MotionLimits& p) {
  p.max_speed = n.number("max_speed", 0.05, robot::kMaxSpeed);
  p.max_turn = n.number("max_turn", 0.05, robot::kMaxTurnRate);
  p.accel = n.number("accel", 0.05, 10.0);
  p.turn_accel = n.number("turn_accel", 0.05, 30.0);
}

void read_section(config::Node& n, LocalPlannerConfig& p) {
  p.horizon_s = n.number("horizon_s", 0.1, 5.0);
  p.score_horizon_s = n.number("score_horizon_s", 0.1, 5.0);
  p.stop_clearance = n.number("stop_clearance", robot::kMinClearance, 0.5);
  p.check_resolution = n.number("check_resolution", 0.001, 0.05);
  p.preferred_clearance = n.number("preferred_clearance", 0.0, 1.0);
  p.dynamic_slow_radius = n.number("dynamic_slow_radius", robot::kDynamicRadius, 5.0);
  p.dynamic_speed_cap = n.number("dynamic_speed_cap", 0.0, robot::kMaxSpeedNearDynamic);
  p.dynamic_keep = n.number("dynamic_keep", 0.0, 5.0);
  p.lookahead = n.number("lookahead", 0.1, 3.0);
  p.path_width = n.number("path_width", 0.05, 2.0);
  p.heading_blend = n.number("heading_blend", 0.0, 5.0);
  p.blind_angle = n.number("blind_angle", 0.5, kPi);
  p.blind_speed = n.number("blind_speed", 0.0, robot::kMaxSpeed);
  p.trail_spacing = n.number("trail_spacing", 0.01, 0.5);
  p.trail_lookback = n.number("trail_lookback", 0.0, 2.0);
  p.trail_cone = n.number("trail_cone", 0.05, kPi);
  p.final_approach_radius = n.number("final_approach_radius", 0.05, 3.0);
  p.final_approach_max = n.number("final_approach_max", 0.05, 5.0);
  if (n.ok() && p.final_approach_max < p.final_approach_radius)
    app::fail_order(n, "final_approach_max", "not be below", "final_approach_radius", p.final_approach_radius);
  p.final_speed = n.number("final_speed", 0.01, robot::kMaxSpeed);
  p.final_gain = n.number("final_gain", 0.1, 10.0);
  p.final_turn = n.number("final_turn", 0.05, robot::kMaxTurnRate);
  p.final_turn_gain = n.number("final_turn_gain", 0.1, 10.0);
  p.tolerance_xy = n.number("tolerance_xy", 0.005, 0.5);
  p.tolerance_theta = n.number("tolerance_theta", 0.005, 0.5);
  p.arrive_speed = n.number("arrive_speed", 0.0, 0.2);
  p.arrive_turn = n.number("arrive_turn", 0.0, 0.5);
  config::Node w = n.child("weights");
  if (w.ok()) {
    p.w_progress = w.number("progress", 0.0, 100.0);
    p.w_path = w.number("path", 0.0, 100.0);
    p.w_heading = w.number("heading", 0.0, 100.0);
    p.w_clearance = w.number("clearance", 0.0, 100.0);
    p.w_dynamic = w.number("dynamic", 0.0, 100.0);
    p.w_speed = w.number("speed", 0.0, 100.0);
    p.w_collision = w.number("collision", 0.0, 100.0);
  }
}

void read_section(config::Node& n, RecoveryConfig& p) {
  p.progress_step = n.number("progress_step", 0.01, 2.0);
  p.no_progress_s = n.number("no_progress_s", 0.5, 120.0);
  p.blocked_s = n.number("blocked_s", 0.1, 60.0);
  p.dynamic_patience_s = n.number("dynamic_patience_s", 0.0, 120.0);
  p.dynamic_near = n.number("dynamic_near", 0.0, 5.0);
  p.oscillation_flips = app::small_int(n, "oscillation_flips", 1, 100);
  p.oscillation_window_s = n.number("oscillation_window_s", 0.5, 120.0);
  p.clear_budget_s = n.number("clear_budget_s", 0.0, 60.0);
  p.rotate_budget_s = n.number("rotate_budget_s", 0.0, 60.0);
  p.back_off_budget_s = n.number("back_off_budget_s", 0.0, 60.0);
  p.alternative_budget_s = n.number("alternative_budget_s", 0.0, 300.0);
  p.wait_budget_s = n.number("wait_budget_s", 0.0, 300.0);
  p.total_budget_s = n.number("total_budget_s", 1.0, 3600.0);
  p.rotate_speed = n.number("rotate_speed", 0.05, robot::kMaxTurnRate);
  p.back_off_speed = n.number("back_off_speed", 0.01, 0.2);  // the safety monitor's backwards limit
  p.back_off_distance = n.number("back_off_distance", 0.0, 1.0);
  p.stop_clearance = n.number("stop_clearance", robot::kMinClearance, 0.5);
  p.blind_angle = n.number("blind_angle", 0.5, kPi);
  p.block_ahead = n.number("block_ahead", 0.1, 3.0);
  p.idle_limit_s = n.number("idle_limit_s", 1.0, 24.0);  // the rule: never 25 s without moving
  p.nudge_distance = n.number("nudge_distance", 0.005, 0.5);
  p.nudge_speed = n.number("nudge_speed", 0.01, robot::kMaxSpeed);
  p.still_speed = n.number("still_speed", 0.0, 0.1);
  p.still_turn = n.number("still_turn", 0.0, 0.5);
}

}  // namespace pp::control

namespace pp::nodes {

void read_section(config::Node& n, PlanningNodeConfig& p) {
  p.resolution = n.number("resolution", 0.01, 0.2);
  p.replan_period_s = n.number("replan_period_s", 0.2, 60.0);
  n.section("costmap", p.costmap);
  n.section("planner", p.planner);
}

void read_section(config::Node& n, ControlNodeConfig& p) {
  p.mission_command_max_age_s = n.number("mission_command_max_age_s", 0.02, 5.0);
  n.section("limits", p.local.limits);
  p.recovery.limits = p.local.limits;
  n.section("local", p.local);
  n.section("recovery", p.recovery);
}

}  // namespace pp::nodes
