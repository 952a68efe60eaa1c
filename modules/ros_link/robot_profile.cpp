// Reads a robot profile (config/robots/*.yaml) with the project's validating reader.
#include "ros_link/robot_profile.hpp"

#include <cmath>

#include "core/robot.hpp"

namespace pp::ros_link {

void read_section(config::Node& n, RobotTopics& t) {
  t.laser = n.text("laser");
  t.odom = n.text("odom");
  t.cmd_vel = n.text("cmd_vel");
  t.open_door = n.text("open_door");
  t.speak = n.text("speak");
}

void read_section(config::Node& n, RobotFrames& f) {
  f.map = n.text("map");
  f.odom = n.text("odom");
  f.base = n.text("base");
  f.laser = n.text("laser");
}

void read_section(config::Node& n, RobotProfile& p) {
  p.name = n.text("name");
  n.section("topics", p.topics);
  n.section("frames", p.frames);
  config::Node fp = n.child("footprint");
  if (fp.ok()) {
    p.footprint_x_min = fp.number("x_min", -2.0, 0.0);
    p.footprint_x_max = fp.number("x_max", 0.0, 2.0);
    p.footprint_y_min = fp.number("y_min", -2.0, 0.0);
    p.footprint_y_max = fp.number("y_max", 0.0, 2.0);
  }
  config::Node limits = n.child("limits");
  if (limits.ok()) {
    p.max_speed = limits.number("max_speed", 0.0, robot::kMaxSpeed);
    p.max_turn_rate = limits.number("max_turn_rate", 0.0, robot::kMaxTurnRate);
  }
  config::Node laser = n.child("laser");
  if (laser.ok()) {
    p.laser_min_beams = static_cast<int>(laser.integer("min_beams", 1, 1024));
    p.laser_max_nan_fraction = laser.number("max_nan_fraction", 0.0, 1.0);
  }
  config::Node link = n.child("link");
  if (link.ok()) {
    p.sensor_timeout_s = link.number("sensor_timeout", 0.05, 2.0);
    p.master_check_period_s = link.number("master_check_period", 0.1, 10.0);
    p.stamp_max_lag_s = link.number("stamp_max_lag", 0.01, 5.0);
    p.stamp_max_lead_s = link.number("stamp_max_lead", 0.01, 5.0);
    p.stamp_reanchor_s = link.number("stamp_reanchor", 0.1, 60.0);
    p.command_timeout_s = link.number("command_timeout", 0.02, 1.0);
  }
  config::Node watch = n.child("watch");
  if (watch.ok()) {
    p.watch_prefix = watch.text("prefix");
    p.watch_rate_hz = watch.number("rate_hz", 0.5, 50.0);
  }
}

Result<RobotProfile> load_robot_profile(const std::string& path) {
  auto p = config::read_file<RobotProfile>(path);
  if (!p) return p;
  const auto same = [](double a, double b) { return std::fabs(a - b) < 1e-9; };
  if (!same(p->footprint_x_min, robot::kFootprintXMin) || !same(p->footprint_x_max, robot::kFootprintXMax) ||
      !same(p->footprint_y_min, robot::kFootprintYMin) || !same(p->footprint_y_max, robot::kFootprintYMax)) {
    return Error{path +
                 ": key 'footprint': picopilot is built for PICO's footprint x [-0.10, 0.10], "
                 "y [-0.20, 0.20] m; another robot's footprint is not supported"};
  }
  for (const std::string* topic : {&p->topics.laser, &p->topics.odom, &p->topics.cmd_vel, &p->topics.open_door,
                                   &p->topics.speak, &p->watch_prefix}) {
    if (topic->empty() || (*topic)[0] != '/')
      return Error{path + ": topic '" + *topic + "': expected an absolute ROS name (starting with /)"};
  }
  return p;
}

}  // namespace pp::ros_link
