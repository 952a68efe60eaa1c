// The module sections of the configuration: each parameter is declared here once, by the getter
// that reads it into its member (key, member, range; the member's initializer is the compiled
// default, which tests/config/shipped_config_test.cpp holds equal to config/picopilot.yaml).
// Ranges are what the modules accept; the robot's hard limits (0.5 m/s, 1.2 rad/s) are enforced
// in the "robot" section.
#include "app/config_sections.hpp"

#include <cstdio>
#include <string>

#include "core/geometry.hpp"
#include "core/robot.hpp"

namespace pp::app {
namespace {
// Records "key 'control.local.final_approach_max' must not be below control.local.final_approach_radius
// (0.45)" (the wording of the reader's own cross-checks).
void fail_order(config::Node& n, const std::string& key, const char* relation, const std::string& other,
                double other_value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", other_value);
  n.fail(key, std::string("must ") + relation + " " + n.key_path(other) + " (" + buf + ")");
}
}  // namespace
}  // namespace pp::app

namespace pp::safety {

void read_section(config::Node& n, SafetyParams& p) {
  n.number("max_brake", p.max_brake, 0.1, 10.0);
  n.number("max_angular_brake", p.max_angular_brake, 0.1, 30.0);
  n.number("dynamic_speed", p.dynamic_speed, 0.0, 0.3);
  n.number("dynamic_radius", p.dynamic_radius, 0.8, 5.0);
  n.number("obstacles_max_age", p.obstacles_max_age, 0.01, 10.0);
  n.number("min_clearance", p.min_clearance, 0.05, 0.5);
  n.number("scan_max_age", p.scan_max_age, 0.01, 1.0);
  n.number("odom_max_age", p.odom_max_age, 0.01, 1.0);
  n.number("command_max_age", p.command_max_age, 0.01, 1.0);
  n.number("heartbeat_max_age", p.heartbeat_max_age, 0.01, 10.0);
  n.integer("max_deadline_misses", p.max_deadline_misses, 0, 63);
  n.number("deadline_window", p.deadline_window, 0.01, 100.0);
  n.number("recovery_hold", p.recovery_hold, 0.0, 100.0);
  n.number("min_valid_fraction", p.min_valid_fraction, 0.001, 1.0);
  n.integer("min_returns", p.min_returns, 0, 1000);
  n.number("fault_brake", p.fault_brake, 0.1, 10.0);
  if (n.ok() && p.fault_brake < p.max_brake)
    app::fail_order(n, "fault_brake", "not be below", "max_brake", p.max_brake);
  n.number("fault_angular_brake", p.fault_angular_brake, 0.1, 30.0);
  if (n.ok() && p.fault_angular_brake < p.max_angular_brake)
    app::fail_order(n, "fault_angular_brake", "not be below", "max_angular_brake", p.max_angular_brake);
  n.number("max_unseen_speed", p.max_unseen_speed, 0.0, 0.5);
  n.number("self_hit_depth", p.self_hit_depth, 0.0, 0.1);
  n.boolean("compensate_motion", p.compensate_motion);
  n.number("actuation_delay", p.actuation_delay, 0.0, 0.5);
  n.boolean("rotate_when_blocked", p.rotate_when_blocked);
  n.number("max_sight_age", p.max_sight_age, 0.05, 5.0);
  if (n.ok() && p.max_sight_age < p.scan_max_age)
    app::fail_order(n, "max_sight_age", "not be below", "scan_max_age", p.scan_max_age);
  n.integer("frozen_scan_limit", p.frozen_scan_limit, 1, 1000);
  // At least the robot's limits, so that no commanded motion looks like a jump.
  n.number("odom_jump_speed", p.odom_jump_speed, robot::kMaxSpeed, 10.0);
  n.number("odom_jump_distance", p.odom_jump_distance, 0.0, 1.0);
  n.number("odom_jump_turn_rate", p.odom_jump_turn_rate, robot::kMaxTurnRate, 30.0);
  n.number("odom_jump_angle", p.odom_jump_angle, 0.0, 1.0);
}

}  // namespace pp::safety

namespace pp::sim {

void read_section(config::Node& n, SimParams& p) {
  n.number("max_linear_accel", p.max_linear_accel, 0.0, 100.0);
  n.number("max_angular_accel", p.max_angular_accel, 0.0, 100.0);
  n.number("dead_man_s", p.dead_man_s, 0.01, 10.0);
  n.boolean("keep_last_command", p.keep_last_command);
  n.number("range_noise_sigma", p.range_noise_sigma, 0.0, 0.1);
  const std::string nr = n.choice("no_return", {"zero", "infinity", "beyond_max"});
  p.no_return = nr == "zero" ? NoReturn::zero : nr == "infinity" ? NoReturn::infinity : NoReturn::beyond_max;
  n.number("wheel_factor_max", p.wheel_factor_max, 0.0, 0.1);
  n.number("wheel_factor_period_s", p.wheel_factor_period_s, 0.1, 1000.0);
  n.number("odom_noise_xy", p.odom_noise_xy, 0.0, 0.1);
  n.number("odom_noise_theta", p.odom_noise_theta, 0.0, 0.1);
  n.number("actor_pause_margin_m", p.actor_pause_margin_m, -1.0, 2.0);
  n.number("start_clearance_m", p.start_clearance_m, 0.0, 1.0);
  n.number("person_in_front_gap_m", p.person_in_front_gap_m, 0.0, 5.0);
  n.number("person_in_front_radius_m", p.person_in_front_radius_m, 0.05, 1.0);
  n.number("box_in_path_gap_m", p.box_in_path_gap_m, 0.0, 5.0);
  n.number("box_in_path_size_m", p.box_in_path_size_m, 0.05, 2.0);
}

}  // namespace pp::sim

namespace pp::localization {

void read_section(config::Node& n, LocalizationParams& p) {
  n.integer("min_particles", p.min_particles, 50, 100000);
  n.integer("max_particles", p.max_particles, 50, 100000);
  if (p.max_particles < p.min_particles) n.fail("max_particles", "must not be below min_particles");
  n.integer("filter_beams", p.filter_beams, 10, 1000);
  n.integer("refine_beams", p.refine_beams, 10, 1024);
  n.number("agreement_distance", p.agreement_distance, 0.005, 0.5);
  n.number("agreement_converged", p.agreement_converged, 0.05, 1.0);
  n.number("field_resolution", p.field_resolution, 0.005, 0.2);
  n.number("free_clearance", p.free_clearance, 0.0, 0.5);
  n.integer("min_filter_beams", p.min_filter_beams, 1, 1000);
  if (n.ok() && p.filter_beams < p.min_filter_beams)
    app::fail_order(n, "min_filter_beams", "not exceed", "filter_beams", p.filter_beams);
  n.integer("max_beam_evaluations", p.max_beam_evaluations, 1000, 100000000);
  if (n.ok() && p.max_beam_evaluations < static_cast<int64_t>(p.min_filter_beams) * p.min_particles) {
    n.fail("max_beam_evaluations", "must be at least min_filter_beams * min_particles (" +
                                       std::to_string(p.min_filter_beams * p.min_particles) + ")");
  }
  n.number("sigma_hit_min", p.sigma_hit_min, 0.005, 1.0);
  n.number("sigma_hit_max", p.sigma_hit_max, 0.005, 2.0);
  if (n.ok() && p.sigma_hit_max < p.sigma_hit_min)
    app::fail_order(n, "sigma_hit_max", "not be below", "sigma_hit_min", p.sigma_hit_min);
  n.number("alpha_xx", p.alpha_xx, 0.0, 1.0);
  n.number("alpha_xy", p.alpha_xy, 0.0, 1.0);
  n.number("alpha_xt", p.alpha_xt, 0.0, 1.0);
  n.number("alpha_tt", p.alpha_tt, 0.0, 1.0);
  n.number("alpha_tx", p.alpha_tx, 0.0, 1.0);
  n.number("jitter_xy", p.jitter_xy, 0.0, 0.2);
  n.number("jitter_theta", p.jitter_theta, 0.0, 0.2);
  n.number("update_min_translation", p.update_min_translation, 0.0, 1.0);
  n.number("update_min_rotation", p.update_min_rotation, 0.0, 1.0);
  n.number("refine_max_correction", p.refine_max_correction, 0.01, 5.0);
  n.number("agreement_lost", p.agreement_lost, 0.0, 1.0);
  if (n.ok() && p.agreement_lost >= p.agreement_converged)
    app::fail_order(n, "agreement_lost", "be below", "agreement_converged", p.agreement_converged);
  n.number("converged_spread_xy", p.converged_spread_xy, 0.005, 2.0);
  n.number("converged_spread_theta", p.converged_spread_theta, 0.005, 1.0);
  n.number("consistency_xy", p.consistency_xy, 0.01, 2.0);
  n.number("consistency_theta", p.consistency_theta, 0.01, 1.0);
  n.integer("converge_count", p.converge_count, 1, 1000);
  n.integer("suspect_count", p.suspect_count, 1, 1000);
  n.integer("lost_count", p.lost_count, 1, 10000);
  if (n.ok() && p.lost_count < p.suspect_count)
    app::fail_order(n, "lost_count", "not be below", "suspect_count", p.suspect_count);
  n.integer("min_valid_beams", p.min_valid_beams, 3, 1000);
  n.integer("stuck_count", p.stuck_count, 1, 10000);
  n.number("stuck_search_radius", p.stuck_search_radius, 0.0, 2.0);
  n.number("far_range", p.far_range, 0.1, 10.0);
  n.number("far_fraction_converged", p.far_fraction_converged, 0.0, 1.0);
  n.boolean("global_check", p.global_check);
  n.number("global_check_agreement", p.global_check_agreement, 0.5, 1.0);
  n.number("global_check_margin", p.global_check_margin, 0.0, 0.99);
  n.integer("global_check_confirm", p.global_check_confirm, 1, 1000);
  n.number("mask_margin", p.mask_margin, 0.0, 1.0);
}

}  // namespace pp::localization

namespace pp::mission {

void read_section(config::Node& n, EscapeConfig& p) {
  const std::string s = n.choice("strategy", {"gap", "wall-follow"});
  p.strategy = s == "gap" ? EscapeStrategy::gap : EscapeStrategy::wall_follow;
  n.number("max_speed", p.max_speed, 0.05, 0.5);
  n.number("stop_travel", p.corridor.stop_travel, 3.1, 10.0);
  n.number("max_turn", p.max_turn, 0.05, robot::kMaxTurnRate);
  n.number("search_turn_rate", p.search_turn_rate, 0.05, robot::kMaxTurnRate);
  p.search_angle = 2.0 * kPi + n.number("search_overlap", 0.0, kPi);
  n.number("search_timeout_s", p.search_timeout_s, 1.0, 300.0);
  n.number("relocate_speed", p.relocate_speed, 0.01, robot::kMaxSpeed);
  n.number("relocate_timeout_s", p.relocate_timeout_s, 1.0, 300.0);
  n.number("approach_speed", p.approach_speed, 0.01, robot::kMaxSpeed);
  n.number("pre_entrance", p.pre_entrance, 0.0, 3.0);
  n.number("approach_tolerance", p.approach_tolerance, 0.005, 0.5);
  n.number("approach_heading_tolerance", p.approach_heading_tolerance, 0.005, 0.5);
  n.number("approach_timeout_s", p.approach_timeout_s, 1.0, 600.0);
  n.integer("confirm_detections", p.openings.confirm_detections, 1, 100);
  n.number("exit_depth", p.openings.exit_depth, 0.3, 5.0);
  n.number("idle_limit_s", p.idle_limit_s, 1.0, 24.0);  // the rule: never 25 s without moving
  n.section("gap", p.gap);
  n.section("corridor", p.corridor);
  n.section("free_direction", p.free_direction);
  n.section("clearance", p.clearance);
  n.section("wall_follow", p.wall_follow);
}

void read_section(config::Node& n, GapParams& p) {
  n.number("min_width", p.min_width, 0.1, 3.0);
  n.number("max_width", p.max_width, 0.1, 5.0);
  if (n.ok() && p.max_width < p.min_width) app::fail_order(n, "max_width", "not be below", "min_width", p.min_width);
  n.number("collinear_angle", p.collinear_angle, 0.0, 1.0);
  n.number("collinear_offset", p.collinear_offset, 0.0, 1.0);
  n.number("min_depth", p.min_depth, 0.05, 5.0);
  n.integer("min_free_beams", p.min_free_beams, 1, 1000);
  n.number("min_free_fraction", p.min_free_fraction, 0.0, 1.0);
  n.number("occlusion_tolerance", p.occlusion_tolerance, 0.0, 1.0);
  n.number("min_piece_length", p.min_piece_length, 0.0, 3.0);
  n.number("corner_piece_length", p.corner_piece_length, 0.0, 5.0);
  n.number("perpendicular_tolerance", p.perpendicular_tolerance, 0.0, 1.0);
  n.number("on_line_tolerance", p.on_line_tolerance, 0.0, 0.5);
  n.number("edge_margin", p.edge_margin, 0.0, 1.0);
  n.number("side_margin", p.side_margin, 0.0, 1.0);
}

void read_section(config::Node& n, CorridorParams& p) {
  // stop_travel is escape.stop_travel (the rule's number, kept at the top of the section).
  n.number("speed", p.speed, 0.01, robot::kMaxSpeed);
  n.number("lateral_gain", p.lateral_gain, 0.0, 10.0);
  n.number("max_lateral", p.max_lateral, 0.0, robot::kMaxSpeed);
  n.number("heading_gain", p.heading_gain, 0.0, 10.0);
  n.number("max_turn", p.max_turn, 0.05, robot::kMaxTurnRate);
  n.number("sideways_below_width", p.sideways_below_width, 0.0, 3.0);
  n.number("min_travel", p.min_travel, 3.0, 10.0);
  if (n.ok() && p.min_travel > p.stop_travel) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", p.stop_travel);
    n.fail("min_travel", std::string("must not exceed escape.stop_travel (") + buf + ")");
  }
  n.number("correction_gain", p.correction_gain, 0.0, 1.0);
  n.number("front_stop", p.front_stop, 0.05, 2.0);
}

void read_section(config::Node& n, FreeDirectionParams& p) {
  n.number("radius", p.radius, robot::kHalfDiagonal, 1.0);
  n.number("lookahead", p.lookahead, 0.1, 5.0);
}

void read_section(config::Node& n, ClearanceParams& p) {
  n.number("slow_distance", p.slow_distance, 0.0, 1.0);
  n.number("stop_distance", p.stop_distance, robot::kMinClearance, 0.5);
  if (n.ok() && p.slow_distance < p.stop_distance)
    app::fail_order(n, "slow_distance", "not be below", "stop_distance", p.stop_distance);
  n.number("push_speed", p.push_speed, 0.0, 0.2);
}

void read_section(config::Node& n, WallFollowParams& p) {
  n.number("speed", p.speed, 0.01, robot::kMaxSpeed);
  n.number("wall_distance", p.wall_distance, 0.25, 2.0);
  n.number("detect_distance", p.detect_distance, 0.25, 3.0);
  n.number("front_half_cone", p.front_half_cone, 0.01, 1.5);
  n.number("side_half_cone", p.side_half_cone, 0.01, 1.5);
  n.number("exit_free_extra", p.exit_free_extra, 0.0, 5.0);
  n.integer("exit_cone_beams", p.exit_cone_beams, 1, 1000);
  n.number("exit_free_range", p.exit_free_range, 0.1, 10.0);
  n.number("corridor_max_width", p.corridor_max_width, 0.3, 5.0);
  n.number("turn_rate", p.turn_rate, 0.05, robot::kMaxTurnRate);
  n.number("max_turn_s", p.max_turn_s, 0.5, 60.0);
  n.number("find_wall_timeout_s", p.find_wall_timeout_s, 1.0, 600.0);
  n.number("max_pass_distance", p.max_pass_distance, 0.1, 10.0);
  n.number("follow_timeout_s", p.follow_timeout_s, 1.0, 600.0);
}

void read_section(config::Node& n, HospitalConfig& p) {
  const double turn = robot::kMaxTurnRate;
  n.number("converge_hold_s", p.converge_hold_s, 0.0, 30.0);
  n.number("localize_turn_rate", p.localize_turn_rate, 0.0, turn);
  n.number("localize_sweep_s", p.localize_sweep_s, 1.0, 300.0);
  n.number("localize_report_s", p.localize_report_s, 1.0, 3600.0);
  n.number("lost_debounce_s", p.lost_debounce_s, 0.0, 10.0);
  n.number("goal_tolerance_xy", p.goal_tolerance_xy, 0.005, 0.5);
  n.number("goal_tolerance_theta", p.goal_tolerance_theta, 0.005, 0.5);
  n.number("facing_tolerance", p.facing_tolerance, 0.01, 0.1745);
  n.number("settle_s", p.settle_s, 0.0, 60.0);
  n.integer("turn_after_repositions", p.turn_after_repositions, 0, 100);
  n.number("turn_gain", p.turn_gain, 0.1, 10.0);
  n.number("turn_rate", p.turn_rate, 0.01, turn);
  n.number("turn_timeout_s", p.turn_timeout_s, 0.5, 120.0);
  n.integer("front_confirm_steps", p.front_confirm_steps, 1, 100);
  n.number("front_window_s", p.front_window_s, 0.1, 60.0);
  n.integer("max_nudges", p.max_nudges, 0, 100);
  n.number("nudge_turn_rate", p.nudge_turn_rate, 0.01, turn);
  n.number("nudge_s", p.nudge_s, 0.01, 10.0);
  n.number("nudge_pause_s", p.nudge_pause_s, 0.0, 10.0);
  n.number("announce_hold_s", p.announce_hold_s, 0.0, 30.0);
  n.number("route_retry_s", p.route_retry_s, 0.1, 60.0);
  n.number("blocked_replan_s", p.blocked_replan_s, 0.5, 300.0);
  n.number("nav_timeout_s", p.nav_timeout_s, 1.0, 3600.0);
  n.number("idle_limit_s", p.idle_limit_s, 1.0, 24.0);  // the rule: never 25 s without moving
  n.number("idle_move_s", p.idle_move_s, 0.1, 10.0);
  n.number("idle_turn_rate", p.idle_turn_rate, 0.01, turn);
  n.number("still_distance", p.still_distance, 0.001, 1.0);
  n.number("still_angle", p.still_angle, 0.001, 1.0);
}

}  // namespace pp::mission

namespace pp::sensing {

void read_section(config::Node& n, ScanParams& p) {
  n.number("min_valid_fraction", p.min_valid_fraction, 0.001, 1.0);
  n.integer("frozen_repeats", p.frozen_repeats, 0, 100);
  n.number("angle_tolerance", p.angle_tolerance, 0.0, 0.01);
  n.number("increment_tolerance", p.increment_tolerance, 0.0, 1e-4);
  n.number("range_limit_tolerance", p.range_limit_tolerance, 0.0, 0.1);
}

void read_section(config::Node& n, OdometryParams& p) {
  n.number("max_speed", p.max_speed, 0.05, 5.0);
  n.number("max_turn", p.max_turn, 0.05, 10.0);
  n.number("margin", p.margin, 1.0, 10.0);
  n.number("position_slack", p.position_slack, 0.0, 0.1);
  n.number("angle_slack", p.angle_slack, 0.0, 0.1);
}

}  // namespace pp::sensing

namespace pp::obstacles {

void read_section(config::Node& n, DoorParams& p) {
  n.integer("min_hits", p.min_hits, 1, 1000);
  n.integer("min_passes", p.min_passes, 1, 1000);
  n.number("end_margin", p.end_margin, 0.0, 0.5);
}

void read_section(config::Node& n, TrackerParams& p) {
  n.number("map_tolerance", p.map_tolerance, 0.01, 0.5);
  n.number("grid_resolution", p.grid_resolution, 0.005, 0.2);
  n.number("grid_padding", p.grid_padding, 0.0, 10.0);
  n.number("cluster_gap", p.cluster_gap, 0.01, 1.0);
  n.integer("min_cluster_points", p.min_cluster_points, 1, 1000);
  n.number("gate", p.gate, 0.05, 5.0);
  n.number("measurement_noise", p.measurement_noise, 0.001, 1.0);
  n.number("accel_noise", p.accel_noise, 0.01, 20.0);
  n.number("initial_speed_std", p.initial_speed_std, 0.01, 10.0);
  n.number("size_shrink_rate", p.size_shrink_rate, 0.0, 1.0);
  n.number("dynamic_speed", p.dynamic_speed, 0.01, 2.0);
  n.number("dynamic_after_s", p.dynamic_after_s, 0.0, 10.0);
  n.number("static_speed", p.static_speed, 0.0, 2.0);
  if (n.ok() && p.static_speed >= p.dynamic_speed)
    app::fail_order(n, "static_speed", "be below", "dynamic_speed", p.dynamic_speed);
  n.number("static_after_s", p.static_after_s, 0.0, 10.0);
  n.number("drop_after_s", p.drop_after_s, 0.05, 10.0);
  n.number("blind_keep_s", p.blind_keep_s, 0.0, 30.0);
  n.number("track_claim", p.track_claim, 0.0, 1.0);
  n.integer("publish_after_hits", p.publish_after_hits, 1, 100);
  n.section("doors", p.doors);
}

}  // namespace pp::obstacles

namespace pp::planning {

void read_section(config::Node& n, CostmapConfig& p) {
  n.number("lethal_radius", p.lethal_radius, 0.10, 1.0);
  n.number("circumscribed_radius", p.circumscribed_radius, 0.10, 1.5);
  if (n.ok() && p.circumscribed_radius < p.lethal_radius)
    app::fail_order(n, "circumscribed_radius", "not be below", "lethal_radius", p.lethal_radius);
  n.number("preferred_radius", p.preferred_radius, 0.10, 3.0);
  if (n.ok() && p.preferred_radius < p.circumscribed_radius)
    app::fail_order(n, "preferred_radius", "not be below", "circumscribed_radius", p.circumscribed_radius);
  n.number("obstacle_decay_s", p.obstacle_decay_s, 0.1, 3600.0);
  n.number("tracked_decay_s", p.tracked_decay_s, 0.05, 60.0);
  n.boolean("mark_dynamic", p.mark_dynamic);
  n.number("dynamic_margin", p.dynamic_margin, 0.0, 1.0);
  n.number("mark_range", p.mark_range, 0.1, 10.0);
  n.number("clear_range", p.clear_range, 0.1, 10.0);
  n.boolean("clear_on_no_return", p.clear_on_no_return);
  n.number("static_explained_radius", p.static_explained_radius, 0.0, 0.5);
  n.boolean("infer_doors", p.infer_doors);
  n.integer("door_min_beams", p.door_min_beams, 1, 1000);
}

void read_section(config::Node& n, PlannerConfig& p) {
  n.number("cost_weight", p.cost_weight, 0.0, 100.0);
  n.number("goal_region_radius", p.goal_region_radius, 0.0, 3.0);
  n.number("start_escape_radius", p.start_escape_radius, 0.0, 2.0);
  n.number("path_spacing", p.smoother.spacing, 0.02, 1.0);
}

}  // namespace pp::planning

namespace pp::control {

void read_section(config::Node& n, MotionLimits& p) {
  n.number("max_speed", p.max_speed, 0.05, robot::kMaxSpeed);
  n.number("max_turn", p.max_turn, 0.05, robot::kMaxTurnRate);
  n.number("accel", p.accel, 0.05, 10.0);
  n.number("turn_accel", p.turn_accel, 0.05, 30.0);
}

void read_section(config::Node& n, LocalPlannerConfig& p) {
  n.number("horizon_s", p.horizon_s, 0.1, 5.0);
  n.number("score_horizon_s", p.score_horizon_s, 0.1, 5.0);
  n.number("stop_clearance", p.stop_clearance, robot::kMinClearance, 0.5);
  n.number("check_resolution", p.check_resolution, 0.001, 0.05);
  n.number("preferred_clearance", p.preferred_clearance, 0.0, 1.0);
  n.number("dynamic_slow_radius", p.dynamic_slow_radius, robot::kDynamicRadius, 5.0);
  n.number("dynamic_speed_cap", p.dynamic_speed_cap, 0.0, robot::kMaxSpeedNearDynamic);
  n.number("dynamic_keep", p.dynamic_keep, 0.0, 5.0);
  n.number("dynamic_horizon_s", p.dynamic_horizon_s, 0.1, 10.0);
  n.number("dynamic_react_s", p.dynamic_react_s, 0.0, 5.0);
  n.number("lookahead", p.lookahead, 0.1, 3.0);
  n.number("path_width", p.path_width, 0.05, 2.0);
  n.number("heading_blend", p.heading_blend, 0.0, 5.0);
  n.number("blind_angle", p.blind_angle, 0.5, kPi);
  n.number("blind_speed", p.blind_speed, 0.0, robot::kMaxSpeed);
  n.number("trail_spacing", p.trail_spacing, 0.01, 0.5);
  n.number("trail_lookback", p.trail_lookback, 0.0, 2.0);
  n.number("trail_cone", p.trail_cone, 0.05, kPi);
  n.number("final_approach_radius", p.final_approach_radius, 0.05, 3.0);
  n.number("final_approach_max", p.final_approach_max, 0.05, 5.0);
  if (n.ok() && p.final_approach_max < p.final_approach_radius)
    app::fail_order(n, "final_approach_max", "not be below", "final_approach_radius", p.final_approach_radius);
  n.number("final_speed", p.final_speed, 0.01, robot::kMaxSpeed);
  n.number("final_gain", p.final_gain, 0.1, 10.0);
  n.number("final_turn", p.final_turn, 0.05, robot::kMaxTurnRate);
  n.number("final_turn_gain", p.final_turn_gain, 0.1, 10.0);
  n.number("tolerance_xy", p.tolerance_xy, 0.005, 0.5);
  n.number("tolerance_theta", p.tolerance_theta, 0.005, 0.5);
  n.number("arrive_speed", p.arrive_speed, 0.0, 0.2);
  n.number("arrive_turn", p.arrive_turn, 0.0, 0.5);
  config::Node w = n.child("weights");
  if (w.ok()) {
    w.number("progress", p.w_progress, 0.0, 100.0);
    w.number("path", p.w_path, 0.0, 100.0);
    w.number("heading", p.w_heading, 0.0, 100.0);
    w.number("clearance", p.w_clearance, 0.0, 100.0);
    w.number("dynamic", p.w_dynamic, 0.0, 100.0);
    w.number("speed", p.w_speed, 0.0, 100.0);
    w.number("collision", p.w_collision, 0.0, 100.0);
  }
}

void read_section(config::Node& n, RecoveryConfig& p) {
  n.number("progress_step", p.progress_step, 0.01, 2.0);
  n.number("no_progress_s", p.no_progress_s, 0.5, 120.0);
  n.number("blocked_s", p.blocked_s, 0.1, 60.0);
  n.number("dynamic_patience_s", p.dynamic_patience_s, 0.0, 120.0);
  n.number("dynamic_near", p.dynamic_near, 0.0, 5.0);
  n.integer("oscillation_flips", p.oscillation_flips, 1, 100);
  n.number("oscillation_window_s", p.oscillation_window_s, 0.5, 120.0);
  n.number("clear_budget_s", p.clear_budget_s, 0.0, 60.0);
  n.number("rotate_budget_s", p.rotate_budget_s, 0.0, 60.0);
  n.number("back_off_budget_s", p.back_off_budget_s, 0.0, 60.0);
  n.number("alternative_budget_s", p.alternative_budget_s, 0.0, 300.0);
  n.number("wait_budget_s", p.wait_budget_s, 0.0, 300.0);
  n.number("total_budget_s", p.total_budget_s, 1.0, 3600.0);
  n.number("rotate_speed", p.rotate_speed, 0.05, robot::kMaxTurnRate);
  n.number("back_off_speed", p.back_off_speed, 0.01, 0.2);  // the safety monitor's backwards limit
  n.number("back_off_distance", p.back_off_distance, 0.0, 1.0);
  n.number("stop_clearance", p.stop_clearance, robot::kMinClearance, 0.5);
  n.number("blind_angle", p.blind_angle, 0.5, kPi);
  n.number("block_ahead", p.block_ahead, 0.1, 3.0);
  n.number("idle_limit_s", p.idle_limit_s, 1.0, 24.0);  // the rule: never 25 s without moving
  n.number("nudge_distance", p.nudge_distance, 0.005, 0.5);
  n.number("nudge_speed", p.nudge_speed, 0.01, robot::kMaxSpeed);
  n.number("still_speed", p.still_speed, 0.0, 0.1);
  n.number("still_turn", p.still_turn, 0.0, 0.5);
}

}  // namespace pp::control

namespace pp::nodes {

void read_section(config::Node& n, PlanningNodeConfig& p) {
  n.number("resolution", p.resolution, 0.01, 0.2);
  n.number("replan_period_s", p.replan_period_s, 0.2, 60.0);
  n.section("costmap", p.costmap);
  n.section("planner", p.planner);
}

void read_section(config::Node& n, ControlNodeConfig& p) {
  n.number("mission_command_max_age_s", p.mission_command_max_age_s, 0.02, 5.0);
  n.number("people_margin", p.people_margin, 0.0, 1.0);
  n.section("limits", p.local.limits);
  p.recovery.limits = p.local.limits;
  n.section("local", p.local);
  n.section("recovery", p.recovery);
}

}  // namespace pp::nodes
