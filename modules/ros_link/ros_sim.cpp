// RosSim: one loop at 100 Hz on the calling thread: ROS callbacks (spinOnce: speech, door bell),
// the base references that arrived since (taken on a spinner thread of their own, so their
// arrival time is exact), the world advanced to now, the referee fed from the truth; every 1/30 s
// a scan and an odometry sample go out, stamped with the wall clock as the course simulator did.
#include "ros_link/ros_sim.hpp"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "core/robot.hpp"
#include "emc/convert.hpp"
#include "nodes/sim_node.hpp"
#include "referee/referee.hpp"
#include "ros_link/ros_convert.hpp"
#include "rt/clock.hpp"

namespace pp::ros_link {

struct RosSim::Impl {
  Impl(const map::Map& map, const scenario::Scenario& scenario, sim::World w, const RobotProfile& p, RosSimOptions opts)
      : profile(p),
        options(std::move(opts)),
        world(std::move(w)),
        referee(map, scenario),
        time_limit_s(scenario.time_limit_s) {
    if (options.record) recorder = std::make_unique<record::Recorder>(map, *options.record);
    ros::NodeHandle nh;
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    laser_pub = nh.advertise<sensor_msgs::LaserScan>(profile.topics.laser, 2);
    odom_pub = nh.advertise<nav_msgs::Odometry>(profile.topics.odom, 4);
    ros::NodeHandle cmd_nh;
    cmd_nh.setCallbackQueue(&cmd_queue);
    cmd_sub = cmd_nh.subscribe(profile.topics.cmd_vel, 64, &Impl::on_cmd, this, hints);
    pending.reserve(256);
    if (!options.latency_path.empty()) {
      scan_times.reserve(1 << 16);
      command_times.reserve(1 << 18);
    }
    cmd_spinner = std::make_unique<ros::AsyncSpinner>(1, &cmd_queue);
    cmd_spinner->start();
    speak_sub = nh.subscribe(profile.topics.speak, 16, &Impl::on_speak, this);
    door_sub = nh.subscribe(profile.topics.open_door, 8, &Impl::on_door, this);
  }

  int64_t world_now() const { return started ? rt::monotonic_now() - origin : 0; }

  ~Impl() { cmd_spinner->stop(); }

  // Spinner thread: only notes the reference and when it came.
  void on_cmd(const geometry_msgs::Twist::ConstPtr& t) {
    const rt::Nanos arrival = rt::monotonic_now();
    std::lock_guard<std::mutex> lock(mutex);
    if (pending.size() < pending.capacity()) pending.push_back({arrival, *t});
    if (!options.latency_path.empty() && command_times.size() < command_times.capacity())
      command_times.push_back(arrival);
  }

  // Loop thread: applies the references at their arrival times. The course simulator:
  // holonomic, each reference held until the next; the world clips it to the limits.
  void apply_commands() {
    std::lock_guard<std::mutex> lock(mutex);
    for (const Pending& p : pending) {
      if (!started) {
        started = true;
        origin = p.arrival;
        std::printf("ros-sim: first base reference: the clock starts\n");
        std::fflush(stdout);
      }
      world.command(p.twist.linear.x, p.twist.linear.y, p.twist.angular.z, p.arrival - origin);
    }
    pending.clear();
  }

  // Per scan: publication -> first reference that arrived after it (before the next scan).
  void write_latencies() const {
    std::ofstream out(options.latency_path);
    std::size_t c = 0;
    for (std::size_t i = 0; i < scan_times.size(); ++i) {
      const rt::Nanos next = i + 1 < scan_times.size() ? scan_times[i + 1] : INT64_MAX;
      while (c < command_times.size() && command_times[c] < scan_times[i]) ++c;
      if (c < command_times.size() && command_times[c] < next)
        out << (command_times[c] - scan_times[i]) / 1000.0 << "\n";
    }
    if (!out) std::fprintf(stderr, "picopilot ros-sim: cannot write %s\n", options.latency_path.c_str());
  }

  void on_speak(const std_msgs::String::ConstPtr& s) {
    const int64_t t = world_now();
    world.advance_to(t);
    std::printf("Pico says: %s\n", s->data.c_str());
    std::fflush(stdout);
    nodes::announce_world(world, t, pp::emc::cabinet_named(s->data), s->data, referee, recorder.get());
  }

  void on_door(const std_msgs::Empty::ConstPtr&) {
    const int64_t t = world_now();
    world.advance_to(t);
    const bool opened = world.request_open_door(world.pose());
    std::printf("ros-sim: door request: %s\n", opened ? "the door opens" : "no closed door in front of the robot");
    std::fflush(stdout);
  }

  void publish_sensors(int64_t t) {
    const ros::Time stamp = ros::Time::now();
    msgs::LaserScan scan{};
    if (world.scan(t, scan)) {
      sensor_msgs::LaserScan out;
      to_ros_scan(scan, out);
      out.header.stamp = stamp;
      out.header.frame_id = profile.frames.laser;
      out.header.seq = ++laser_seq;
      if (!options.latency_path.empty()) {
        std::lock_guard<std::mutex> lock(mutex);
        if (scan_times.size() < scan_times.capacity()) scan_times.push_back(rt::monotonic_now());
      }
      laser_pub.publish(out);
      last_scan = scan;
      have_scan = true;
    }
    msgs::Odometry odom{};
    world.odometry(t, odom);
    nav_msgs::Odometry out;
    to_ros_odometry(odom, out);
    out.header.stamp = stamp;
    out.header.frame_id = profile.frames.odom;
    out.child_frame_id = profile.frames.base;
    out.header.seq = ++odom_seq;
    odom_pub.publish(out);
  }

  void record_frame(double t) {
    recorder->add_frame(nodes::world_frame(world, t, std::nullopt, have_scan ? &last_scan : nullptr));
  }

  RobotProfile profile;
  RosSimOptions options;
  sim::World world;
  referee::Referee referee;
  double time_limit_s;
  std::unique_ptr<record::Recorder> recorder;
  ros::CallbackQueue cmd_queue;  // before the subscriber that puts callbacks on it
  ros::Publisher laser_pub, odom_pub;
  ros::Subscriber cmd_sub, speak_sub, door_sub;
  std::unique_ptr<ros::AsyncSpinner> cmd_spinner;
  struct Pending {
    rt::Nanos arrival;
    geometry_msgs::Twist twist;
  };
  std::mutex mutex;  // pending and the latency logs, between the spinner and the loop
  std::vector<Pending> pending;
  std::vector<rt::Nanos> scan_times, command_times;
  bool started = false;
  rt::Nanos origin = 0;
  uint32_t laser_seq = 0, odom_seq = 0;
  msgs::LaserScan last_scan{};
  bool have_scan = false;
};

RosSim::RosSim(const map::Map& map, const scenario::Scenario& scenario, sim::World world, const RobotProfile& profile,
               RosSimOptions options)
    : impl_(std::make_unique<Impl>(map, scenario, std::move(world), profile, std::move(options))) {}

RosSim::~RosSim() {
  if (impl_->recorder) impl_->recorder->finish();
}

referee::Report RosSim::run(const std::atomic<bool>& stop) {
  Impl& s = *impl_;
  const auto wall_start = std::chrono::steady_clock::now();
  const rt::Nanos base_period = rt::from_millis(10);
  const rt::Nanos sensor_period = static_cast<rt::Nanos>(1e9 / robot::kLaserRateHz);
  rt::Nanos next = rt::monotonic_now();
  rt::Nanos next_sensors = next;
  double next_progress = s.options.progress_period_s;
  double next_record = 0.0;
  double done_at = NAN;
  while (!stop.load() && ros::ok()) {
    next += base_period;
    const rt::Nanos now = rt::monotonic_now();
    if (next < now) next = now;  // a late loop skips ahead instead of catching up
    std::this_thread::sleep_for(std::chrono::nanoseconds(next - now));
    ros::spinOnce();
    s.apply_commands();
    const int64_t t = s.world_now();
    s.world.advance_to(t);
    if (s.started) {
      nodes::observe_world(s.world, t, s.referee, s.recorder.get());
    }
    if (rt::monotonic_now() >= next_sensors) {
      next_sensors += sensor_period;
      s.publish_sensors(t);
    }
    const double ts = t * 1e-9;
    if (s.recorder && s.started && ts >= next_record) {
      next_record += 0.1;
      s.record_frame(ts);
    }
    if (!s.options.quiet && s.started && ts >= next_progress) {
      next_progress += s.options.progress_period_s;
      const Pose2 p = s.world.pose();
      std::printf("[%7.2f s] robot (%.2f, %.2f, %+.2f)  clearance %.2f m\n", ts, p.x, p.y, p.theta,
                  s.world.clearance());
      std::fflush(stdout);
    }
    if (std::isnan(done_at) && std::isfinite(s.referee.mission_done_t())) done_at = ts;
    if (std::isfinite(done_at) && ts >= done_at + s.options.settle_s) break;
    if (ts >= s.time_limit_s) break;
  }
  if (!s.options.latency_path.empty()) s.write_latencies();
  s.referee.set_wall_time_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  return s.referee.report();
}

Result<std::string> RosSim::write_png(const std::string& path, const std::string& result) {
  if (!impl_->recorder) return Error{"write_png: the run was not recorded"};
  impl_->record_frame(impl_->world.now() * 1e-9);
  impl_->recorder->finish();
  return impl_->recorder->write_png(path, result);
}

}  // namespace pp::ros_link
