// The simulator as the robot's base on the bus: publishes base/scan, base/odom and sim/truth, obeys
// the safety monitor alone (its command handed over in-process, never read from the bus), and lets the referee judge
// the run from ground truth (announcements from mission/event, the belief from localization/pose, for statistics only).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "map/map.hpp"
#include "record/recorder.hpp"
#include "referee/referee.hpp"
#include "rt/bus.hpp"
#include "rt/latest_value.hpp"
#include "rt/task.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace pp::nodes {

struct SimNodeOptions {
  rt::TaskSpec base{"sim_base", rt::from_millis(10), rt::from_millis(10), 80};
  rt::TaskSpec sensors{"sim_sensors", rt::kNanosPerSecond / 30, rt::from_millis(20), 79};
  std::optional<record::Options> record;  // pictures of the run
  double record_period_s = 0.1;           // one recorder frame per this much simulated time
  bool print_speech = true;               // "Pico says: ..." for every announcement
};

// What the robot touched and whether its own motion closed the gap: the clearance where the robot
// was kContactLookBackS ago (along the base's command: a contact zeroes the true motion, not the
// command; the objects where they are now) against the clearance here.
// For the referee at a contact onset.
constexpr double kContactLookBackS = 0.05;
referee::ContactInfo contact_info(const sim::World& world) noexcept;
// Feeds the referee the truth at world time t; a contact onset is described (contact_info) and,
// when recording, marked on the picture.
void observe_world(sim::World& world, int64_t t, referee::Referee& referee, record::Recorder* recorder);
// The referee hears `text` (naming `cabinet`, -1 for none) at world time t, with the true pose;
// an arrival claim (not talk) is marked on the picture when recording.
void announce_world(const sim::World& world, int64_t t, int cabinet, const std::string& text, referee::Referee& referee,
                    record::Recorder* recorder);

// One picture frame of the world at t (s): the truth, the estimate if any, `scan` drawn from the
// true pose, and the doors, boxes, actors and people as they are now.
record::Frame world_frame(const sim::World& world, double t, const std::optional<Pose2>& estimate,
                          const msgs::LaserScan* scan);

class SimNode {
 public:
  SimNode(rt::Bus& bus, const map::Map& map, const scenario::Scenario& scenario, sim::World world,
          SimNodeOptions options);
  ~SimNode();

  rt::Task& base_task();
  rt::Task& sensor_task();

  // Its publishers of base/scan and base/odom, for the safety monitor to trust these alone.
  rt::Origin scan_origin() const noexcept;
  rt::Origin odometry_origin() const noexcept;
  // The only command the base obeys: the safety monitor writes it here (SafetyNode::command_to);
  // until it does, the robot stands.
  rt::LatestValue<msgs::BaseCommand>& command_input() noexcept;

  // World time (s) since the node's first step.
  double sim_time_s() const noexcept;
  referee::Report report() const;
  void set_wall_time_s(double seconds);
  // Writes the run's PNG (if recording) with `result` as the picture's second title line.
  Result<std::string> write_png(const std::string& path, const std::string& result);
  // Marks an escape opening on the picture (if recording).
  void add_opening(const record::OpeningMark& opening);
  const sim::World& world() const noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<rt::Task> base_;
  std::unique_ptr<rt::Task> sensors_;
};

}  // namespace pp::nodes
