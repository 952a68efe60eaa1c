// RosBase: roscpp callbacks on one spinner thread feed the bus; a sender thread wakes on every
// base/cmd and sends the safety monitor's command (handed over in-process) as a Twist; a watcher thread asks the master
// whether it is still there; the link task (real time) only reads atomics.
#include "ros_link/ros_base.hpp"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "msgs/topics.hpp"
#include "ros_link/ros_session.hpp"
#include "ros_link/stamp_mapper.hpp"
#include "rt/log.hpp"

namespace pp::ros_link {

const char* to_string(LinkState s) noexcept {
  switch (s) {
    case LinkState::waiting:
      return "waiting for the robot";
    case LinkState::ok:
      return "ok";
    case LinkState::no_laser:
      return "lost: no laser";
    case LinkState::no_odometry:
      return "lost: no odometry";
    case LinkState::no_master:
      return "lost: no ROS master";
  }
  return "?";
}

namespace {

StampLimits limits_of(const RobotProfile& p) {
  StampLimits l;
  l.max_lag_ns = rt::from_seconds(p.stamp_max_lag_s);
  l.max_lead_ns = rt::from_seconds(p.stamp_max_lead_s);
  l.reanchor_ns = rt::from_seconds(p.stamp_reanchor_s);
  return l;
}

// Counters written by one thread, read by any.
struct AtomicCounters {
  std::atomic<uint64_t> scans{0}, odometry{0}, unstamped{0}, reanchored{0}, twists{0}, zero_twists{0}, lost{0};
  std::array<std::atomic<uint64_t>, kRefusalKinds> refused{};
};

class LinkTask;

}  // namespace

struct RosBase::Impl {
  Impl(rt::Bus& bus, const RobotProfile& p, rt::TaskSpec spec);
  ~Impl();

  void on_laser(const sensor_msgs::LaserScan::ConstPtr& msg);
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg);
  void subscribe();  // the robot's sensors (watcher thread, or before the threads start)
  void advertise();  // what goes to the robot (sender thread, or before the threads start)
  void refuse(Refusal why, const char* topic);
  bool admit(Refusal why, StampMapper& stamps, const ros::Time& stamp, rt::Nanos receipt, const std::string& topic,
             int64_t& stamp_ns);
  void send_loop();
  void master_loop();
  void publish_twist(const geometry_msgs::Twist& t, bool own_zero);
  LinkState judge(rt::Nanos now) noexcept;

  RobotProfile profile;
  // Bus side. scan_pub/odom_pub are used by the spinner thread only; the rest by the sender.
  rt::Publisher<msgs::LaserScan> scan_pub;
  rt::Publisher<msgs::Odometry> odom_pub;
  rt::Subscriber<msgs::BaseCommand> command_wake;  // base/cmd, only to wake the sender
  rt::Subscriber<msgs::MissionEvent> event_sub;
  rt::Subscriber<msgs::OpenDoorRequest> door_sub;
  msgs::LaserScan scan_buffer{};  // spinner thread: converted here, then copied into a chunk
  StampMapper laser_stamps, odom_stamps;

  // ROS side, on a queue of our own so nothing else in the process runs our callbacks.
  ros::CallbackQueue queue;
  std::unique_ptr<ros::NodeHandle> nh;
  ros::Subscriber laser_sub, odom_sub;
  ros::Publisher cmd_pub, door_pub, speak_pub;
  std::unique_ptr<ros::AsyncSpinner> spinner;

  AtomicCounters counters;
  std::atomic<rt::Nanos> last_scan_receipt{0}, last_odom_receipt{0};
  std::atomic<bool> master_ok{true};
  std::atomic<LinkState> state{LinkState::waiting};
  std::atomic<bool> stop{false};
  rt::LatestValue<msgs::BaseCommand> command;               // the safety monitor's, written in-process
  std::array<rt::Nanos, kRefusalKinds> last_refusal_log{};  // spinner thread only
  std::unique_ptr<rt::Task> task;
  std::thread sender, watcher;
};

namespace {

class LinkTask final : public rt::Task {
 public:
  LinkTask(rt::TaskSpec spec, RosBase::Impl& impl) : rt::Task(std::move(spec)), impl_(impl) {}
  void step(rt::Nanos now) noexcept override {
    const LinkState before = impl_.state.load();
    const LinkState after = impl_.judge(now);
    if (after == before) return;
    impl_.state.store(after);
    if (after == LinkState::ok)
      rt::log_info("robot link: ok (%s)", impl_.profile.name.c_str());
    else if (after != LinkState::waiting) {
      if (before == LinkState::ok || before == LinkState::waiting) impl_.counters.lost.fetch_add(1);
      rt::log_error("robot link: %s: stopping the base", to_string(after));
    }
  }

 private:
  RosBase::Impl& impl_;
};

}  // namespace

RosBase::Impl::Impl(rt::Bus& bus, const RobotProfile& p, rt::TaskSpec spec)
    : profile(p),
      scan_pub(bus, topics::kBaseScan),
      odom_pub(bus, topics::kBaseOdom),
      command_wake(bus, topics::kBaseCommand),
      event_sub(bus, topics::kMissionEvent, rt::QueueKind::queued, 64),
      door_sub(bus, topics::kOpenDoorRequest, rt::QueueKind::queued, 8),
      laser_stamps(limits_of(p)),
      odom_stamps(limits_of(p)) {
  nh = std::make_unique<ros::NodeHandle>();
  nh->setCallbackQueue(&queue);
  subscribe();
  advertise();
  task = std::make_unique<LinkTask>(std::move(spec), *this);
  spinner = std::make_unique<ros::AsyncSpinner>(1, &queue);
  spinner->start();
  sender = std::thread([this] { send_loop(); });
  watcher = std::thread([this] { master_loop(); });
}

RosBase::Impl::~Impl() {
  stop.store(true);
  if (sender.joinable()) sender.join();
  if (watcher.joinable()) watcher.join();
  // The robot holds the last reference: leave it standing.
  publish_twist(geometry_msgs::Twist{}, true);
  spinner->stop();
  laser_sub.shutdown();
  odom_sub.shutdown();
  // Give the zero Twist a moment to leave before the publisher closes.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  cmd_pub.shutdown();
  door_pub.shutdown();
  speak_pub.shutdown();
}

// roscpp registers a topic with the master only when the process has no endpoint on it yet: the
// old ones go first, so that a restarted master hears of us again.
void RosBase::Impl::subscribe() {
  laser_sub.shutdown();
  odom_sub.shutdown();
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  laser_sub = nh->subscribe(profile.topics.laser, 2, &Impl::on_laser, this, hints);
  odom_sub = nh->subscribe(profile.topics.odom, 4, &Impl::on_odometry, this, hints);
}

void RosBase::Impl::advertise() {
  cmd_pub.shutdown();
  door_pub.shutdown();
  speak_pub.shutdown();
  cmd_pub = nh->advertise<geometry_msgs::Twist>(profile.topics.cmd_vel, 4);
  door_pub = nh->advertise<std_msgs::Empty>(profile.topics.open_door, 4);
  speak_pub = nh->advertise<std_msgs::String>(profile.topics.speak, 8);
}

void RosBase::Impl::refuse(Refusal why, const char* topic) {
  const int k = static_cast<int>(why);
  const uint64_t n = counters.refused[k].fetch_add(1) + 1;
  // One line per kind and second, with the running count: a flood stays readable.
  const rt::Nanos now = rt::monotonic_now();
  if (now - last_refusal_log[k] >= rt::kNanosPerSecond || n == 1) {
    last_refusal_log[k] = now;
    rt::log_warn("robot link: refused a message on %s: %s (%llu so far)", topic, to_string(why),
                 static_cast<unsigned long long>(n));
  }
}

// The stamp of a message that passed its content checks (why == none), or the refusal counted.
bool RosBase::Impl::admit(Refusal why, StampMapper& stamps, const ros::Time& stamp, rt::Nanos receipt,
                          const std::string& topic, int64_t& stamp_ns) {
  MappedStamp mapped;
  if (why == Refusal::none) {
    mapped = stamps.map(to_nanos(stamp), receipt);
    why = mapped.refusal;
  }
  if (why != Refusal::none) {
    refuse(why, topic.c_str());
    return false;
  }
  if (mapped.unstamped) counters.unstamped.fetch_add(1);
  if (mapped.reanchored) {
    counters.reanchored.fetch_add(1);
    rt::log_warn("robot link: the clock of %s jumped; its stamps follow it", topic.c_str());
  }
  stamp_ns = mapped.stamp_ns;
  return true;
}

void RosBase::Impl::on_laser(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const rt::Nanos receipt = rt::monotonic_now();
  const Refusal why = to_bus_scan(*msg, profile, scan_buffer);
  if (!admit(why, laser_stamps, msg->header.stamp, receipt, profile.topics.laser, scan_buffer.header.stamp_ns)) return;
  scan_pub.publish(scan_buffer);
  counters.scans.fetch_add(1);
  last_scan_receipt.store(receipt);
}

void RosBase::Impl::on_odometry(const nav_msgs::Odometry::ConstPtr& msg) {
  const rt::Nanos receipt = rt::monotonic_now();
  msgs::Odometry odom{};
  const Refusal why = to_bus_odometry(*msg, odom);
  if (!admit(why, odom_stamps, msg->header.stamp, receipt, profile.topics.odom, odom.header.stamp_ns)) return;
  odom_pub.publish(odom);
  counters.odometry.fetch_add(1);
  last_odom_receipt.store(receipt);
}

void RosBase::Impl::publish_twist(const geometry_msgs::Twist& t, bool own_zero) {
  cmd_pub.publish(t);
  counters.twists.fetch_add(1);
  if (own_zero) counters.zero_twists.fetch_add(1);
}

LinkState RosBase::Impl::judge(rt::Nanos now) noexcept {
  const rt::Nanos scan = last_scan_receipt.load(), odom = last_odom_receipt.load();
  if (!master_ok.load()) return LinkState::no_master;
  const rt::Nanos timeout = rt::from_seconds(profile.sensor_timeout_s);
  if (scan == 0 && odom == 0) return LinkState::waiting;
  if (scan == 0 || now - scan > timeout) return LinkState::no_laser;
  if (odom == 0 || now - odom > timeout) return LinkState::no_odometry;
  return LinkState::ok;
}

void RosBase::Impl::send_loop() {
  rt::WaitSet ws;
  command_wake.attach(ws);
  const rt::Nanos timeout = rt::from_seconds(profile.command_timeout_s);
  rt::Nanos last_command = rt::monotonic_now();
  rt::Nanos last_own_zero = 0;
  uint64_t epoch = master_epoch();
  while (!stop.load()) {
    ws.timed_wait(20 * rt::kNanosPerMilli);
    if (master_epoch() != epoch) {  // a restarted master: register the references again
      epoch = master_epoch();
      advertise();
    }
    const rt::Nanos now = rt::monotonic_now();
    const bool linked = master_ok.load();
    command_wake.update();  // the command itself comes in-process
    if (msgs::BaseCommand c; command.read(c)) {
      last_command = now;
      // Without the master the robot may still hear us: it gets zeros, whatever was asked.
      publish_twist(linked ? to_twist(c) : geometry_msgs::Twist{}, !linked);
    } else if (now - last_command > timeout && now - last_own_zero > timeout) {
      // The safety monitor is silent (stalled or gone): the robot holds its last reference.
      publish_twist(geometry_msgs::Twist{}, true);
      last_own_zero = now;
    }
    event_sub.drain([&](const msgs::MissionEvent& e) {
      if (e.kind != msgs::MissionEventKind::announcement) return;
      std_msgs::String s;
      s.data = e.text;
      speak_pub.publish(s);
    });
    door_sub.drain([&](const msgs::OpenDoorRequest&) { door_pub.publish(std_msgs::Empty{}); });
  }
}

void RosBase::Impl::master_loop() {
  const auto period = std::chrono::duration<double>(profile.master_check_period_s);
  auto next = std::chrono::steady_clock::now();
  while (!stop.load()) {
    const bool ok = master_reachable();
    if (ok != master_ok.load()) {
      if (ok) {
        // It may be a new master that knows nothing of us: register everything again.
        rt::log_info("robot link: the ROS master at %s is back; registering again", master_uri().c_str());
        subscribe();
        note_master_back();
      }
      master_ok.store(ok);
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    while (!stop.load() && std::chrono::steady_clock::now() < next)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

RosBase::RosBase(rt::Bus& bus, const RobotProfile& profile, rt::TaskSpec link_spec)
    : impl_(std::make_unique<Impl>(bus, profile, std::move(link_spec))) {}
RosBase::~RosBase() = default;

rt::Task& RosBase::link_task() { return *impl_->task; }
rt::Origin RosBase::scan_origin() const noexcept { return impl_->scan_pub.origin(); }
rt::Origin RosBase::odometry_origin() const noexcept { return impl_->odom_pub.origin(); }
rt::LatestValue<msgs::BaseCommand>& RosBase::command_input() noexcept { return impl_->command; }
LinkState RosBase::state() const noexcept { return impl_->state.load(); }

LinkCounters RosBase::counters() const noexcept {
  LinkCounters c;
  const AtomicCounters& a = impl_->counters;
  c.scans = a.scans.load();
  c.odometry = a.odometry.load();
  c.unstamped = a.unstamped.load();
  c.reanchored = a.reanchored.load();
  c.twists = a.twists.load();
  c.zero_twists = a.zero_twists.load();
  c.lost = a.lost.load();
  for (int k = 0; k < kRefusalKinds; ++k) c.refused[k] = a.refused[k].load();
  return c;
}

std::string RosBase::summary() const {
  const LinkCounters c = counters();
  uint64_t refused = 0;
  std::string kinds;
  for (int k = 1; k < kRefusalKinds; ++k) {
    if (c.refused[k] == 0) continue;
    refused += c.refused[k];
    kinds += (kinds.empty() ? "" : ", ") + std::string(to_string(static_cast<Refusal>(k))) + " " +
             std::to_string(c.refused[k]);
  }
  std::string s = "robot link (" + impl_->profile.name + " on " + master_uri() + "): laser " + std::to_string(c.scans) +
                  ", odometry " + std::to_string(c.odometry) + ", references sent " + std::to_string(c.twists) +
                  " (own zeros " + std::to_string(c.zero_twists) + "), lost " + std::to_string(c.lost) +
                  " times, refused " + std::to_string(refused);
  if (!kinds.empty()) s += " (" + kinds + ")";
  if (c.unstamped) s += ", unstamped " + std::to_string(c.unstamped);
  if (c.reanchored) s += ", clock jumps " + std::to_string(c.reanchored);
  return s;
}

}  // namespace pp::ros_link
