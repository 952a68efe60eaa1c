// The module sections of the configuration. Ranges are what the modules accept; the robot's hard
// limits (0.5 m/s, 1.2 rad/s) are enforced in the "robot" section.
#include "app/config_sections.hpp"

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
}

}  // namespace pp::localization

namespace pp::mission {

void read_section(config::Node& n, EscapeConfig& p) {
  const std::string s = n.choice("strategy", {"gap", "wall-follow"});
  p.strategy = s == "gap" ? EscapeStrategy::gap : EscapeStrategy::wall_follow;
  p.max_speed = n.number("max_speed", 0.05, 0.5);
  p.corridor.stop_travel = n.number("stop_travel", 3.1, 10.0);
}

}  // namespace pp::mission
