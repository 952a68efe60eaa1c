// The shipped config/picopilot.yaml changes nothing: every module key it sets equals the default the
// program compiles in (system::Parameters{}), and every key reaches exactly its own parameter (a
// changed value changes that field and no other), so a key read into the wrong field cannot hide.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/app_config.hpp"
#include "config/config.hpp"

using namespace pp;
using P = system::Parameters;

namespace {

// A field of system::Parameters under the key path that sets it in the file.
struct Field {
  std::string key;
  std::function<double(const P&)> get;
};

#define FIELD(key, member) Field{key, [](const P& p) { return static_cast<double>(p.member); }}

// The module sections of the file, key by key. Hand-written on purpose: it is the specification the
// reader is checked against.
const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      // safety (max_speed, max_turn, max_accel, max_angular_accel come from "robot")
      FIELD("safety.max_brake", safety.max_brake),
      FIELD("safety.max_angular_brake", safety.max_angular_brake),
      FIELD("safety.dynamic_speed", safety.dynamic_speed),
      FIELD("safety.dynamic_radius", safety.dynamic_radius),
      FIELD("safety.obstacles_max_age", safety.obstacles_max_age),
      FIELD("safety.min_clearance", safety.min_clearance),
      FIELD("safety.scan_max_age", safety.scan_max_age),
      FIELD("safety.odom_max_age", safety.odom_max_age),
      FIELD("safety.command_max_age", safety.command_max_age),
      FIELD("safety.heartbeat_max_age", safety.heartbeat_max_age),
      FIELD("safety.max_deadline_misses", safety.max_deadline_misses),
      FIELD("safety.deadline_window", safety.deadline_window),
      FIELD("safety.recovery_hold", safety.recovery_hold),
      FIELD("safety.min_valid_fraction", safety.min_valid_fraction),
      FIELD("safety.min_returns", safety.min_returns),
      FIELD("safety.fault_brake", safety.fault_brake),
      FIELD("safety.fault_angular_brake", safety.fault_angular_brake),
      FIELD("safety.max_unseen_speed", safety.max_unseen_speed),
      FIELD("safety.self_hit_depth", safety.self_hit_depth),
      FIELD("safety.compensate_motion", safety.compensate_motion),
      FIELD("safety.actuation_delay", safety.actuation_delay),
      FIELD("safety.rotate_when_blocked", safety.rotate_when_blocked),
      FIELD("safety.max_sight_age", safety.max_sight_age),
      FIELD("safety.frozen_scan_limit", safety.frozen_scan_limit),
      FIELD("safety.odom_jump_speed", safety.odom_jump_speed),
      FIELD("safety.odom_jump_distance", safety.odom_jump_distance),
      FIELD("safety.odom_jump_turn_rate", safety.odom_jump_turn_rate),
      FIELD("safety.odom_jump_angle", safety.odom_jump_angle),
      // sim
      FIELD("sim.max_linear_accel", sim.max_linear_accel),
      FIELD("sim.max_angular_accel", sim.max_angular_accel),
      FIELD("sim.dead_man_s", sim.dead_man_s),
      FIELD("sim.keep_last_command", sim.keep_last_command),
      FIELD("sim.range_noise_sigma", sim.range_noise_sigma),
      FIELD("sim.no_return", sim.no_return),
      FIELD("sim.wheel_factor_max", sim.wheel_factor_max),
      FIELD("sim.wheel_factor_period_s", sim.wheel_factor_period_s),
      FIELD("sim.odom_noise_xy", sim.odom_noise_xy),
      FIELD("sim.odom_noise_theta", sim.odom_noise_theta),
      FIELD("sim.actor_pause_margin_m", sim.actor_pause_margin_m),
      FIELD("sim.start_clearance_m", sim.start_clearance_m),
      FIELD("sim.person_in_front_gap_m", sim.person_in_front_gap_m),
      FIELD("sim.person_in_front_radius_m", sim.person_in_front_radius_m),
      FIELD("sim.box_in_path_gap_m", sim.box_in_path_gap_m),
      FIELD("sim.box_in_path_size_m", sim.box_in_path_size_m),
      // localization
      FIELD("localization.min_particles", localization.min_particles),
      FIELD("localization.max_particles", localization.max_particles),
      FIELD("localization.filter_beams", localization.filter_beams),
      FIELD("localization.refine_beams", localization.refine_beams),
      FIELD("localization.agreement_distance", localization.agreement_distance),
      FIELD("localization.agreement_converged", localization.agreement_converged),
      FIELD("localization.field_resolution", localization.field_resolution),
      FIELD("localization.free_clearance", localization.free_clearance),
      FIELD("localization.min_filter_beams", localization.min_filter_beams),
      FIELD("localization.max_beam_evaluations", localization.max_beam_evaluations),
      FIELD("localization.sigma_hit_min", localization.sigma_hit_min),
      FIELD("localization.sigma_hit_max", localization.sigma_hit_max),
      FIELD("localization.alpha_xx", localization.alpha_xx),
      FIELD("localization.alpha_xy", localization.alpha_xy),
      FIELD("localization.alpha_xt", localization.alpha_xt),
      FIELD("localization.alpha_tt", localization.alpha_tt),
      FIELD("localization.alpha_tx", localization.alpha_tx),
      FIELD("localization.jitter_xy", localization.jitter_xy),
      FIELD("localization.jitter_theta", localization.jitter_theta),
      FIELD("localization.update_min_translation", localization.update_min_translation),
      FIELD("localization.update_min_rotation", localization.update_min_rotation),
      FIELD("localization.refine_max_correction", localization.refine_max_correction),
      FIELD("localization.agreement_lost", localization.agreement_lost),
      FIELD("localization.converged_spread_xy", localization.converged_spread_xy),
      FIELD("localization.converged_spread_theta", localization.converged_spread_theta),
      FIELD("localization.consistency_xy", localization.consistency_xy),
      FIELD("localization.consistency_theta", localization.consistency_theta),
      FIELD("localization.converge_count", localization.converge_count),
      FIELD("localization.suspect_count", localization.suspect_count),
      FIELD("localization.lost_count", localization.lost_count),
      FIELD("localization.min_valid_beams", localization.min_valid_beams),
      FIELD("localization.stuck_count", localization.stuck_count),
      FIELD("localization.far_range", localization.far_range),
      FIELD("localization.far_fraction_converged", localization.far_fraction_converged),
      FIELD("localization.global_check", localization.global_check),
      FIELD("localization.global_check_agreement", localization.global_check_agreement),
      FIELD("localization.global_check_margin", localization.global_check_margin),
      FIELD("localization.global_check_confirm", localization.global_check_confirm),
      // escape
      FIELD("escape.strategy", escape.strategy),
      FIELD("escape.max_speed", escape.max_speed),
      FIELD("escape.stop_travel", escape.corridor.stop_travel),
      FIELD("escape.max_turn", escape.max_turn),
      FIELD("escape.search_turn_rate", escape.search_turn_rate),
      FIELD("escape.search_overlap", escape.search_angle),
      FIELD("escape.search_timeout_s", escape.search_timeout_s),
      FIELD("escape.relocate_speed", escape.relocate_speed),
      FIELD("escape.relocate_timeout_s", escape.relocate_timeout_s),
      FIELD("escape.approach_speed", escape.approach_speed),
      FIELD("escape.pre_entrance", escape.pre_entrance),
      FIELD("escape.approach_tolerance", escape.approach_tolerance),
      FIELD("escape.approach_heading_tolerance", escape.approach_heading_tolerance),
      FIELD("escape.approach_timeout_s", escape.approach_timeout_s),
      FIELD("escape.confirm_detections", escape.openings.confirm_detections),
      FIELD("escape.exit_depth", escape.openings.exit_depth),
      FIELD("escape.idle_limit_s", escape.idle_limit_s),
      FIELD("escape.gap.min_width", escape.gap.min_width),
      FIELD("escape.gap.max_width", escape.gap.max_width),
      FIELD("escape.gap.collinear_angle", escape.gap.collinear_angle),
      FIELD("escape.gap.collinear_offset", escape.gap.collinear_offset),
      FIELD("escape.gap.min_depth", escape.gap.min_depth),
      FIELD("escape.gap.min_free_beams", escape.gap.min_free_beams),
      FIELD("escape.gap.min_free_fraction", escape.gap.min_free_fraction),
      FIELD("escape.gap.occlusion_tolerance", escape.gap.occlusion_tolerance),
      FIELD("escape.gap.min_piece_length", escape.gap.min_piece_length),
      FIELD("escape.gap.corner_piece_length", escape.gap.corner_piece_length),
      FIELD("escape.gap.perpendicular_tolerance", escape.gap.perpendicular_tolerance),
      FIELD("escape.gap.on_line_tolerance", escape.gap.on_line_tolerance),
      FIELD("escape.gap.edge_margin", escape.gap.edge_margin),
      FIELD("escape.gap.side_margin", escape.gap.side_margin),
      FIELD("escape.corridor.speed", escape.corridor.speed),
      FIELD("escape.corridor.lateral_gain", escape.corridor.lateral_gain),
      FIELD("escape.corridor.max_lateral", escape.corridor.max_lateral),
      FIELD("escape.corridor.heading_gain", escape.corridor.heading_gain),
      FIELD("escape.corridor.max_turn", escape.corridor.max_turn),
      FIELD("escape.corridor.sideways_below_width", escape.corridor.sideways_below_width),
      FIELD("escape.corridor.min_travel", escape.corridor.min_travel),
      FIELD("escape.corridor.correction_gain", escape.corridor.correction_gain),
      FIELD("escape.corridor.front_stop", escape.corridor.front_stop),
      FIELD("escape.free_direction.radius", escape.free_direction.radius),
      FIELD("escape.free_direction.lookahead", escape.free_direction.lookahead),
      FIELD("escape.clearance.slow_distance", escape.clearance.slow_distance),
      FIELD("escape.clearance.stop_distance", escape.clearance.stop_distance),
      FIELD("escape.clearance.push_speed", escape.clearance.push_speed),
      FIELD("escape.wall_follow.speed", escape.wall_follow.speed),
      FIELD("escape.wall_follow.wall_distance", escape.wall_follow.wall_distance),
      FIELD("escape.wall_follow.detect_distance", escape.wall_follow.detect_distance),
      FIELD("escape.wall_follow.front_half_cone", escape.wall_follow.front_half_cone),
      FIELD("escape.wall_follow.side_half_cone", escape.wall_follow.side_half_cone),
      FIELD("escape.wall_follow.exit_free_extra", escape.wall_follow.exit_free_extra),
      FIELD("escape.wall_follow.exit_cone_beams", escape.wall_follow.exit_cone_beams),
      FIELD("escape.wall_follow.exit_free_range", escape.wall_follow.exit_free_range),
      FIELD("escape.wall_follow.corridor_max_width", escape.wall_follow.corridor_max_width),
      FIELD("escape.wall_follow.turn_rate", escape.wall_follow.turn_rate),
      FIELD("escape.wall_follow.max_turn_s", escape.wall_follow.max_turn_s),
      FIELD("escape.wall_follow.find_wall_timeout_s", escape.wall_follow.find_wall_timeout_s),
      FIELD("escape.wall_follow.max_pass_distance", escape.wall_follow.max_pass_distance),
      FIELD("escape.wall_follow.follow_timeout_s", escape.wall_follow.follow_timeout_s),
      // sensing
      FIELD("sensing.scan.min_valid_fraction", scan.min_valid_fraction),
      FIELD("sensing.scan.frozen_repeats", scan.frozen_repeats),
      FIELD("sensing.scan.angle_tolerance", scan.angle_tolerance),
      FIELD("sensing.scan.increment_tolerance", scan.increment_tolerance),
      FIELD("sensing.scan.range_limit_tolerance", scan.range_limit_tolerance),
      FIELD("sensing.odometry.max_speed", odometry.max_speed),
      FIELD("sensing.odometry.max_turn", odometry.max_turn),
      FIELD("sensing.odometry.margin", odometry.margin),
      FIELD("sensing.odometry.position_slack", odometry.position_slack),
      FIELD("sensing.odometry.angle_slack", odometry.angle_slack),
      // obstacles
      FIELD("obstacles.map_tolerance", tracker.map_tolerance),
      FIELD("obstacles.grid_resolution", tracker.grid_resolution),
      FIELD("obstacles.grid_padding", tracker.grid_padding),
      FIELD("obstacles.cluster_gap", tracker.cluster_gap),
      FIELD("obstacles.min_cluster_points", tracker.min_cluster_points),
      FIELD("obstacles.gate", tracker.gate),
      FIELD("obstacles.measurement_noise", tracker.measurement_noise),
      FIELD("obstacles.accel_noise", tracker.accel_noise),
      FIELD("obstacles.initial_speed_std", tracker.initial_speed_std),
      FIELD("obstacles.size_shrink_rate", tracker.size_shrink_rate),
      FIELD("obstacles.dynamic_speed", tracker.dynamic_speed),
      FIELD("obstacles.dynamic_after_s", tracker.dynamic_after_s),
      FIELD("obstacles.static_speed", tracker.static_speed),
      FIELD("obstacles.static_after_s", tracker.static_after_s),
      FIELD("obstacles.drop_after_s", tracker.drop_after_s),
      FIELD("obstacles.publish_after_hits", tracker.publish_after_hits),
      FIELD("obstacles.doors.min_hits", tracker.doors.min_hits),
      FIELD("obstacles.doors.min_passes", tracker.doors.min_passes),
      FIELD("obstacles.doors.end_margin", tracker.doors.end_margin),
      // planning
      FIELD("planning.resolution", planning.resolution),
      FIELD("planning.replan_period_s", planning.replan_period_s),
      FIELD("planning.costmap.lethal_radius", planning.costmap.lethal_radius),
      FIELD("planning.costmap.circumscribed_radius", planning.costmap.circumscribed_radius),
      FIELD("planning.costmap.preferred_radius", planning.costmap.preferred_radius),
      FIELD("planning.costmap.obstacle_decay_s", planning.costmap.obstacle_decay_s),
      FIELD("planning.costmap.tracked_decay_s", planning.costmap.tracked_decay_s),
      FIELD("planning.costmap.mark_dynamic", planning.costmap.mark_dynamic),
      FIELD("planning.costmap.mark_range", planning.costmap.mark_range),
      FIELD("planning.costmap.clear_range", planning.costmap.clear_range),
      FIELD("planning.costmap.clear_on_no_return", planning.costmap.clear_on_no_return),
      FIELD("planning.costmap.static_explained_radius", planning.costmap.static_explained_radius),
      FIELD("planning.costmap.infer_doors", planning.costmap.infer_doors),
      FIELD("planning.costmap.door_min_beams", planning.costmap.door_min_beams),
      FIELD("planning.planner.cost_weight", planning.planner.cost_weight),
      FIELD("planning.planner.goal_region_radius", planning.planner.goal_region_radius),
      FIELD("planning.planner.start_escape_radius", planning.planner.start_escape_radius),
      FIELD("planning.planner.path_spacing", planning.planner.smoother.spacing),
      // control: one "limits" for the local planner and the recovery supervisor
      FIELD("control.mission_command_max_age_s", control.mission_command_max_age_s),
      FIELD("control.limits.max_speed", control.local.limits.max_speed),
      FIELD("control.limits.max_speed", control.recovery.limits.max_speed),
      FIELD("control.limits.max_turn", control.local.limits.max_turn),
      FIELD("control.limits.max_turn", control.recovery.limits.max_turn),
      FIELD("control.limits.accel", control.local.limits.accel),
      FIELD("control.limits.accel", control.recovery.limits.accel),
      FIELD("control.limits.turn_accel", control.local.limits.turn_accel),
      FIELD("control.limits.turn_accel", control.recovery.limits.turn_accel),
      FIELD("control.local.horizon_s", control.local.horizon_s),
      FIELD("control.local.score_horizon_s", control.local.score_horizon_s),
      FIELD("control.local.stop_clearance", control.local.stop_clearance),
      FIELD("control.local.check_resolution", control.local.check_resolution),
      FIELD("control.local.preferred_clearance", control.local.preferred_clearance),
      FIELD("control.local.dynamic_slow_radius", control.local.dynamic_slow_radius),
      FIELD("control.local.dynamic_speed_cap", control.local.dynamic_speed_cap),
      FIELD("control.local.dynamic_keep", control.local.dynamic_keep),
      FIELD("control.local.lookahead", control.local.lookahead),
      FIELD("control.local.path_width", control.local.path_width),
      FIELD("control.local.heading_blend", control.local.heading_blend),
      FIELD("control.local.blind_angle", control.local.blind_angle),
      FIELD("control.local.blind_speed", control.local.blind_speed),
      FIELD("control.local.trail_spacing", control.local.trail_spacing),
      FIELD("control.local.trail_lookback", control.local.trail_lookback),
      FIELD("control.local.trail_cone", control.local.trail_cone),
      FIELD("control.local.final_approach_radius", control.local.final_approach_radius),
      FIELD("control.local.final_approach_max", control.local.final_approach_max),
      FIELD("control.local.final_speed", control.local.final_speed),
      FIELD("control.local.final_gain", control.local.final_gain),
      FIELD("control.local.final_turn", control.local.final_turn),
      FIELD("control.local.final_turn_gain", control.local.final_turn_gain),
      FIELD("control.local.tolerance_xy", control.local.tolerance_xy),
      FIELD("control.local.tolerance_theta", control.local.tolerance_theta),
      FIELD("control.local.arrive_speed", control.local.arrive_speed),
      FIELD("control.local.arrive_turn", control.local.arrive_turn),
      FIELD("control.local.weights.progress", control.local.w_progress),
      FIELD("control.local.weights.path", control.local.w_path),
      FIELD("control.local.weights.heading", control.local.w_heading),
      FIELD("control.local.weights.clearance", control.local.w_clearance),
      FIELD("control.local.weights.dynamic", control.local.w_dynamic),
      FIELD("control.local.weights.speed", control.local.w_speed),
      FIELD("control.local.weights.collision", control.local.w_collision),
      FIELD("control.recovery.progress_step", control.recovery.progress_step),
      FIELD("control.recovery.no_progress_s", control.recovery.no_progress_s),
      FIELD("control.recovery.blocked_s", control.recovery.blocked_s),
      FIELD("control.recovery.dynamic_patience_s", control.recovery.dynamic_patience_s),
      FIELD("control.recovery.dynamic_near", control.recovery.dynamic_near),
      FIELD("control.recovery.oscillation_flips", control.recovery.oscillation_flips),
      FIELD("control.recovery.oscillation_window_s", control.recovery.oscillation_window_s),
      FIELD("control.recovery.clear_budget_s", control.recovery.clear_budget_s),
      FIELD("control.recovery.rotate_budget_s", control.recovery.rotate_budget_s),
      FIELD("control.recovery.back_off_budget_s", control.recovery.back_off_budget_s),
      FIELD("control.recovery.alternative_budget_s", control.recovery.alternative_budget_s),
      FIELD("control.recovery.wait_budget_s", control.recovery.wait_budget_s),
      FIELD("control.recovery.total_budget_s", control.recovery.total_budget_s),
      FIELD("control.recovery.rotate_speed", control.recovery.rotate_speed),
      FIELD("control.recovery.back_off_speed", control.recovery.back_off_speed),
      FIELD("control.recovery.back_off_distance", control.recovery.back_off_distance),
      FIELD("control.recovery.stop_clearance", control.recovery.stop_clearance),
      FIELD("control.recovery.blind_angle", control.recovery.blind_angle),
      FIELD("control.recovery.block_ahead", control.recovery.block_ahead),
      FIELD("control.recovery.idle_limit_s", control.recovery.idle_limit_s),
      FIELD("control.recovery.nudge_distance", control.recovery.nudge_distance),
      FIELD("control.recovery.nudge_speed", control.recovery.nudge_speed),
      FIELD("control.recovery.still_speed", control.recovery.still_speed),
      FIELD("control.recovery.still_turn", control.recovery.still_turn),
      // hospital
      FIELD("hospital.converge_hold_s", hospital.converge_hold_s),
      FIELD("hospital.localize_turn_rate", hospital.localize_turn_rate),
      FIELD("hospital.localize_sweep_s", hospital.localize_sweep_s),
      FIELD("hospital.localize_report_s", hospital.localize_report_s),
      FIELD("hospital.lost_debounce_s", hospital.lost_debounce_s),
      FIELD("hospital.goal_tolerance_xy", hospital.goal_tolerance_xy),
      FIELD("hospital.goal_tolerance_theta", hospital.goal_tolerance_theta),
      FIELD("hospital.facing_tolerance", hospital.facing_tolerance),
      FIELD("hospital.settle_s", hospital.settle_s),
      FIELD("hospital.turn_after_repositions", hospital.turn_after_repositions),
      FIELD("hospital.turn_gain", hospital.turn_gain),
      FIELD("hospital.turn_rate", hospital.turn_rate),
      FIELD("hospital.turn_timeout_s", hospital.turn_timeout_s),
      FIELD("hospital.front_confirm_steps", hospital.front_confirm_steps),
      FIELD("hospital.front_window_s", hospital.front_window_s),
      FIELD("hospital.max_nudges", hospital.max_nudges),
      FIELD("hospital.nudge_turn_rate", hospital.nudge_turn_rate),
      FIELD("hospital.nudge_s", hospital.nudge_s),
      FIELD("hospital.nudge_pause_s", hospital.nudge_pause_s),
      FIELD("hospital.announce_hold_s", hospital.announce_hold_s),
      FIELD("hospital.route_retry_s", hospital.route_retry_s),
      FIELD("hospital.blocked_replan_s", hospital.blocked_replan_s),
      FIELD("hospital.nav_timeout_s", hospital.nav_timeout_s),
      FIELD("hospital.idle_limit_s", hospital.idle_limit_s),
      FIELD("hospital.idle_move_s", hospital.idle_move_s),
      FIELD("hospital.idle_turn_rate", hospital.idle_turn_rate),
      FIELD("hospital.still_distance", hospital.still_distance),
      FIELD("hospital.still_angle", hospital.still_angle),
  };
  return f;
}

// Sections whose every key is a module parameter listed above ("robot", "threads", "bus" and
// "health" are checked by app_config_test.cpp).
const std::vector<std::string> kModuleSections = {"safety", "sim", "localization", "escape", "sensing",
                                                  "obstacles", "planning", "control", "hospital"};

std::string config_path() { return std::string(PICOPILOT_SOURCE_DIR) + "/config/picopilot.yaml"; }

void collect_leaves(const YAML::Node& node, const std::string& path, std::vector<std::string>& out) {
  if (!node.IsMap()) {
    out.push_back(path);
    return;
  }
  for (const auto& kv : node) collect_leaves(kv.second, path + "." + kv.first.as<std::string>(), out);
}

std::vector<std::string> module_keys(const YAML::Node& root) {
  std::vector<std::string> keys;
  for (const std::string& s : kModuleSections) collect_leaves(root[s], s, keys);
  return keys;
}

// The scalar at "a.b.c" (reset(), not operator=: assigning a Node would overwrite the tree).
YAML::Node leaf(YAML::Node root, const std::string& key) {
  YAML::Node n = root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    n.reset(n[key.substr(start, dot == std::string::npos ? std::string::npos : dot - start)]);
    if (dot == std::string::npos) return n;
    start = dot + 1;
  }
}

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Other values for a scalar, most likely in range first.
std::vector<std::string> alternatives(const std::string& text) {
  if (text == "true") return {"false"};
  if (text == "false") return {"true"};
  if (text == "gap") return {"wall-follow"};
  if (text == "zero") return {"infinity"};
  const bool integral = text.find_first_of(".eE") == std::string::npos;
  if (integral) {
    const long long v = std::stoll(text);
    return {std::to_string(v + 1), std::to_string(v - 1)};
  }
  const double v = std::stod(text);
  if (v == 0.0) return {"0.001", "0.0001"};
  return {number_text(v * 1.01), number_text(v * 0.99), number_text(v * 1.001), number_text(v * 0.999)};
}

Result<system::Parameters> parameters_from(const std::string& yaml_text) {
  auto config = config::read_text<app::AppConfig>(yaml_text, "picopilot.yaml");
  if (!config) return Error{config.error()};
  return app::system_parameters(*config);
}

}  // namespace

TEST_CASE("shipped config: every module key is listed, and every listed key is in the file", "[config]") {
  const YAML::Node root = YAML::LoadFile(config_path());
  const std::vector<std::string> in_file = module_keys(root);
  std::set<std::string> listed;
  for (const Field& f : fields()) listed.insert(f.key);
  for (const std::string& k : in_file) {
    INFO(k);
    CHECK(listed.count(k) == 1);
  }
  const std::set<std::string> file_set(in_file.begin(), in_file.end());
  for (const std::string& k : listed) {
    INFO(k);
    CHECK(file_set.count(k) == 1);
  }
  CHECK(in_file.size() == file_set.size());
}

TEST_CASE("shipped config: the file sets the parameters the program compiles in", "[config]") {
  auto config = app::load_app_config(config_path());
  INFO(config.error());
  REQUIRE(config.ok());
  const system::Parameters loaded = app::system_parameters(*config);
  const system::Parameters compiled{};
  for (const Field& f : fields()) {
    INFO(f.key);
    if (f.key == "safety.scan_max_age") {
      // The file says 0.0667 s for 2 laser periods, the code 2/30 s: 33 us apart.
      CHECK(f.get(loaded) == Approx(f.get(compiled)).margin(5e-5));
      continue;
    }
    CHECK(f.get(loaded) == f.get(compiled));
  }
  // The safety monitor's limits are the "robot" section's.
  CHECK(loaded.safety.max_speed == compiled.safety.max_speed);
  CHECK(loaded.safety.max_turn == compiled.safety.max_turn);
  CHECK(loaded.safety.max_accel == compiled.safety.max_accel);
  CHECK(loaded.safety.max_angular_accel == compiled.safety.max_angular_accel);
  // The PICO-specific defaults (system.hpp), not the modules' generic ones.
  CHECK(loaded.control.local.stop_clearance == 0.08);
  CHECK(loaded.hospital.localize_turn_rate == 0.8);
  CHECK(loaded.scan.min_valid_fraction == 0.02);
  CHECK(loaded.safety.min_clearance == 0.06);
}

TEST_CASE("shipped config: each key sets its own parameter and no other", "[config]") {
  const std::string path = config_path();
  auto base = parameters_from(YAML::Dump(YAML::LoadFile(path)));
  INFO(base.error());
  REQUIRE(base.ok());
  const std::vector<std::string> keys = module_keys(YAML::LoadFile(path));
  std::set<std::string> listed;
  for (const Field& f : fields()) listed.insert(f.key);
  REQUIRE(keys.size() == listed.size());
  for (const std::string& key : keys) {
    INFO(key);
    const std::string text = leaf(YAML::LoadFile(path), key).as<std::string>();
    std::optional<system::Parameters> changed;
    std::string last_error;
    for (const std::string& alt : alternatives(text)) {
      YAML::Node root = YAML::LoadFile(path);
      leaf(root, key) = alt;
      auto p = parameters_from(YAML::Dump(root));
      if (p.ok()) {
        changed = *p;
        break;
      }
      last_error = p.error();
    }
    INFO(last_error);
    REQUIRE(changed.has_value());
    for (const Field& f : fields()) {
      INFO(f.key);
      if (f.key == key) CHECK(f.get(*changed) != f.get(*base));
      else CHECK(f.get(*changed) == f.get(*base));
    }
  }
}

TEST_CASE("shipped config: new sections report range and order errors by key", "[config]") {
  const std::string path = config_path();
  auto with = [&](const std::string& key, const std::string& value) {
    YAML::Node root = YAML::LoadFile(path);
    leaf(root, key) = value;
    return parameters_from(YAML::Dump(root));
  };
  auto low = with("control.local.stop_clearance", "0.04");
  REQUIRE_FALSE(low.ok());
  CHECK_THAT(low.error(), Catch::EndsWith("key 'control.local.stop_clearance' must be a number in "
                                          "[0.05, 0.5], got 0.04"));
  auto slow = with("obstacles.static_speed", "0.25");
  REQUIRE_FALSE(slow.ok());
  CHECK_THAT(slow.error(), Catch::EndsWith("key 'obstacles.static_speed' must be below "
                                           "obstacles.dynamic_speed (0.2)"));
  auto radius = with("planning.costmap.preferred_radius", "0.2");
  REQUIRE_FALSE(radius.ok());
  CHECK_THAT(radius.error(), Catch::EndsWith("key 'planning.costmap.preferred_radius' must not be "
                                             "below planning.costmap.circumscribed_radius (0.274)"));
  auto idle = with("hospital.idle_limit_s", "25");
  REQUIRE_FALSE(idle.ok());
  CHECK_THAT(idle.error(), Catch::EndsWith("key 'hospital.idle_limit_s' must be a number in [1, 24], got 25"));
  auto brake = with("safety.fault_brake", "1.5");
  REQUIRE_FALSE(brake.ok());
  CHECK_THAT(brake.error(), Catch::EndsWith("key 'safety.fault_brake' must not be below safety.max_brake (2)"));
  auto travel = with("escape.corridor.min_travel", "3.6");
  REQUIRE_FALSE(travel.ok());
  CHECK_THAT(travel.error(), Catch::EndsWith("key 'escape.corridor.min_travel' must not exceed escape.stop_travel (3.5)"));
  auto turn = with("control.limits.max_turn", "1.3");
  REQUIRE_FALSE(turn.ok());
  CHECK_THAT(turn.error(), Catch::EndsWith("key 'control.limits.max_turn' must be a number in [0.05, 1.2], got 1.3"));
}

TEST_CASE("shipped config: a misspelt key in a new section is named with a hint", "[config]") {
  YAML::Node root = YAML::LoadFile(config_path());
  root["control"]["recovery"]["total_budget"] = "90";
  root["control"]["recovery"].remove("total_budget_s");
  auto p = parameters_from(YAML::Dump(root));
  REQUIRE_FALSE(p.ok());
  CHECK_THAT(p.error(), Catch::EndsWith("missing key 'control.recovery.total_budget_s' (a number in "
                                        "[1, 3600]); is 'control.recovery.total_budget' a misspelling?"));
}
