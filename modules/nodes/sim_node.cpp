// SimNode: two tasks around one sim::World. The base task (100 Hz) applies the safety monitor's latest command,
// advances the world and feeds the referee; the sensor task (30 Hz) publishes scans and odometry.
// The world's clock starts at 0 at the first step; bus stamps are on the executor's clock.
#include "nodes/sim_node.hpp"

#include <cmath>
#include <cstdio>
#include <mutex>

#include "msgs/topics.hpp"

namespace pp::nodes {

struct SimNode::Impl {
  Impl(rt::Bus& bus, const map::Map& map, const scenario::Scenario& scenario, sim::World w, SimNodeOptions opts)
      : options(std::move(opts)),
        world(std::move(w)),
        referee(map, scenario),
        scan_pub(bus, topics::kBaseScan),
        odom_pub(bus, topics::kBaseOdom),
        truth_pub(bus, topics::kGroundTruth),
        pose_sub(bus, topics::kPose),
        event_sub(bus, topics::kMissionEvent, rt::QueueKind::queued, 64),
        door_sub(bus, topics::kOpenDoorRequest, rt::QueueKind::queued, 8) {
    if (options.record) recorder = std::make_unique<record::Recorder>(map, *options.record);
  }

  // World time for executor time `now` (the first call fixes the origin).
  int64_t world_time(rt::Nanos now) {
    if (!started) {
      origin = now;
      started = true;
    }
    return now - origin;
  }

  void step_base(rt::Nanos now) noexcept;
  void step_sensors(rt::Nanos now) noexcept;
  void record_frame(double t);

  SimNodeOptions options;
  sim::World world;
  referee::Referee referee;
  std::unique_ptr<record::Recorder> recorder;
  rt::Publisher<msgs::LaserScan> scan_pub;
  rt::Publisher<msgs::Odometry> odom_pub;
  rt::Publisher<msgs::GroundTruth> truth_pub;
  rt::LatestValue<msgs::BaseCommand> command;  // the safety monitor's
  rt::Subscriber<msgs::PoseEstimate> pose_sub;
  rt::Subscriber<msgs::MissionEvent> event_sub;
  rt::Subscriber<msgs::OpenDoorRequest> door_sub;  // an emc program's door bell

  mutable std::mutex mutex;  // the two tasks run on two threads in real time
  bool started = false;
  rt::Nanos origin = 0;
  double next_record_t = 0.0;
  std::vector<Vec2> scan_world;
  msgs::LaserScan last_scan{};
  bool have_scan = false;
};

void SimNode::Impl::step_base(rt::Nanos now) noexcept {
  std::lock_guard<std::mutex> lock(mutex);
  const int64_t t = world_time(now);
  if (msgs::BaseCommand c; command.read(c)) world.command(c.vx, c.vy, c.w, t);
  world.advance_to(t);
  const Pose2 truth = world.pose();
  observe_world(world, t, referee, recorder.get());

  if (pose_sub.update()) {
    const msgs::PoseEstimate& e = *pose_sub.latest();
    referee.estimate(t, truth, Pose2{e.x, e.y, e.theta}, e.converged);
  }
  // Announcements are judged against the true pose at the moment they are heard.
  event_sub.drain([&](const msgs::MissionEvent& event) {
    if (event.kind != msgs::MissionEventKind::announcement) return;
    if (options.print_speech) std::printf("Pico says: %s\n", event.text);
    announce_world(world, t, event.cabinet, event.text, referee, recorder.get());
  });

  door_sub.drain([&](const msgs::OpenDoorRequest&) {
    const bool opened = world.request_open_door(truth);
    if (options.print_speech)
      std::printf("sim: door request: %s\n", opened ? "the door opens" : "no closed door in front of the robot");
  });

  msgs::GroundTruth gt{};
  world.ground_truth(gt);
  gt.header.stamp_ns = now;
  truth_pub.publish(gt);

  if (recorder && t * 1e-9 >= next_record_t) {
    next_record_t += options.record_period_s;
    record_frame(t * 1e-9);
  }
}

void SimNode::Impl::step_sensors(rt::Nanos now) noexcept {
  std::lock_guard<std::mutex> lock(mutex);
  const int64_t t = world_time(now);
  msgs::LaserScan scan{};
  if (world.scan(t, scan)) {
    scan.header.stamp_ns = now;
    scan_pub.publish(scan);
    last_scan = scan;
    have_scan = true;
  }
  msgs::Odometry odom{};
  world.odometry(t, odom);
  odom.header.stamp_ns = now;
  odom_pub.publish(odom);
}

void SimNode::Impl::record_frame(double t) {
  std::optional<Pose2> estimate;
  if (const msgs::PoseEstimate* e = pose_sub.latest(); e && e->converged) estimate = Pose2{e->x, e->y, e->theta};
  recorder->add_frame(world_frame(world, t, estimate, have_scan ? &last_scan : nullptr));
}

referee::ContactInfo contact_info(const sim::World& world) noexcept {
  referee::ContactInfo info;
  const sim::Nearest n = world.nearest();
  switch (n.kind) {
    case sim::ObstacleKind::wall:
      info.object = "wall";
      break;
    case sim::ObstacleKind::door:
      info.object = "door";
      break;
    case sim::ObstacleKind::box:
      info.object = "box";
      break;
    case sim::ObstacleKind::actor:
      info.object = "actor";
      break;
    case sim::ObstacleKind::person:
      info.object = "person";
      break;
    case sim::ObstacleKind::none:
      info.object = "unknown";
      break;
  }
  const Pose2 p = world.pose();
  const sim::Twist v = world.commanded();
  info.robot_speed_mps = std::hypot(v.vx, v.vy);
  const double dt = kContactLookBackS;
  const Vec2 back = position(p) - dt * rotate(Vec2{v.vx, v.vy}, p.theta);
  const Pose2 earlier{back.x, back.y, wrap_angle(p.theta - dt * v.w)};
  info.robot_moving_towards = world.clearance_at(earlier) > world.clearance_at(p) + 1e-4;
  return info;
}

void observe_world(sim::World& world, int64_t t, referee::Referee& referee, record::Recorder* recorder) {
  const sim::Twist v = world.twist();
  const bool contact = world.consume_contact();
  const referee::ContactInfo info = contact ? contact_info(world) : referee::ContactInfo{};
  const uint64_t before = referee.contact_onsets();
  referee.observe(t, world.pose(), v.vx, v.vy, v.w, world.clearance(), contact, info);
  if (recorder != nullptr && referee.contact_onsets() != before) {
    const bool robot = info.robot_moving_towards && info.robot_speed_mps >= referee::kIdleSpeed;
    recorder->add_contact(record::ContactMark{world.pose(), robot});
  }
}

void announce_world(const sim::World& world, int64_t t, int cabinet, const std::string& text, referee::Referee& referee,
                    record::Recorder* recorder) {
  const std::size_t before = referee.claims();
  referee.announce(t, cabinet, world.pose(), text);
  if (recorder != nullptr && referee.claims() != before) {
    const referee::Visit& v = *referee.last_claim();
    recorder->add_visit(record::Visit{v.cabinet, t * 1e-9, world.pose(), v.accepted});
  }
}

record::Frame world_frame(const sim::World& world, double t, const std::optional<Pose2>& estimate,
                          const msgs::LaserScan* scan) {
  record::Frame f;
  f.t = t;
  f.truth = world.pose();
  f.estimate = estimate;
  if (scan != nullptr) {
    record::scan_to_world(scan->ranges, scan->count, scan->angle_min, scan->angle_increment, scan->range_min,
                          scan->range_max, f.truth, f.scan_world);
  }
  for (int d = 0; d < world.door_count(); ++d) f.doors_closed.push_back(world.door_closed(d));
  for (const sim::BoxState& b : world.boxes()) {
    if (b.present) f.boxes.push_back({b.rect.pose, b.rect.length, b.rect.width});
  }
  for (const sim::ActorState& a : world.actors()) {
    f.actors.push_back({a.rect.pose, a.rect.length, a.rect.width});
  }
  for (const sim::PersonState& p : world.people()) {
    if (p.present) f.people.push_back({p.disc.centre, p.disc.radius});
  }
  return f;
}

namespace {

// Binds one of Impl's step functions to an rt task.
class SimTask final : public rt::Task {
 public:
  using Body = void (SimNode::Impl::*)(rt::Nanos) noexcept;
  SimTask(rt::TaskSpec spec, SimNode::Impl& impl, Body body) : rt::Task(std::move(spec)), impl_(impl), body_(body) {}
  void step(rt::Nanos now) noexcept override { (impl_.*body_)(now); }

 private:
  SimNode::Impl& impl_;
  Body body_;
};

}  // namespace

SimNode::SimNode(rt::Bus& bus, const map::Map& map, const scenario::Scenario& scenario, sim::World world,
                 SimNodeOptions options)
    : impl_(std::make_unique<Impl>(bus, map, scenario, std::move(world), std::move(options))) {
  base_ = std::make_unique<SimTask>(impl_->options.base, *impl_, &Impl::step_base);
  sensors_ = std::make_unique<SimTask>(impl_->options.sensors, *impl_, &Impl::step_sensors);
}

SimNode::~SimNode() {
  if (impl_->recorder) impl_->recorder->finish();
}

rt::Task& SimNode::base_task() { return *base_; }
rt::Task& SimNode::sensor_task() { return *sensors_; }
rt::Origin SimNode::scan_origin() const noexcept { return impl_->scan_pub.origin(); }
rt::Origin SimNode::odometry_origin() const noexcept { return impl_->odom_pub.origin(); }
rt::LatestValue<msgs::BaseCommand>& SimNode::command_input() noexcept { return impl_->command; }

double SimNode::sim_time_s() const noexcept {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->world.now() * 1e-9;
}

referee::Report SimNode::report() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->referee.report();
}

void SimNode::set_wall_time_s(double seconds) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->referee.set_wall_time_s(seconds);
}

Result<std::string> SimNode::write_png(const std::string& path, const std::string& result) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->recorder) return Error{"write_png: the run was not recorded"};
  impl_->record_frame(impl_->world.now() * 1e-9);
  impl_->recorder->finish();
  return impl_->recorder->write_png(path, result);
}

void SimNode::add_opening(const record::OpeningMark& opening) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->recorder) impl_->recorder->add_opening(opening);
}

const sim::World& SimNode::world() const noexcept { return impl_->world; }

}  // namespace pp::nodes
