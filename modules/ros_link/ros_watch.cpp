// RosWatch: one thread takes the newest pose, path, odometry and safety status from the bus and
// publishes them for rviz. Bus stamps (monotonic) become ROS time by their age at publication.
#include "ros_link/ros_watch.hpp"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "msgs/topics.hpp"
#include "ros_link/ros_convert.hpp"
#include "ros_link/ros_session.hpp"

namespace pp::ros_link {
namespace {

constexpr double kMapResolution = 0.05;  // m per cell of the published map

nav_msgs::OccupancyGrid occupancy_grid(const map::Map& map, const std::string& frame) {
  const map::Raster r = map::rasterize(map, kMapResolution, 0.5, false);
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame;
  g.header.stamp = ros::Time::now();
  g.info.resolution = static_cast<float>(r.resolution);
  g.info.width = static_cast<uint32_t>(r.cols);
  g.info.height = static_cast<uint32_t>(r.rows);
  g.info.origin.position.x = r.origin_x;
  g.info.origin.position.y = r.origin_y;
  g.info.origin.orientation.w = 1.0;
  g.data.resize(r.cells.size());
  for (std::size_t i = 0; i < r.cells.size(); ++i) g.data[i] = r.cells[i] ? 100 : 0;
  return g;
}

std::string tf_name(const std::string& frame) { return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame; }

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, const Pose2& p,
                                          const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = tf_name(parent);
  t.header.stamp = stamp;
  t.child_frame_id = tf_name(child);
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.rotation = quaternion_of(p.theta);
  return t;
}

}  // namespace

struct RosWatch::Impl {
  Impl(rt::Bus& bus, const RobotProfile& p, const map::Map* map)
      : profile(p),
        pose_sub(bus, topics::kPose),
        path_sub(bus, topics::kPath),
        odom_sub(bus, topics::kBaseOdom),
        scan_sub(bus, topics::kBaseScan),
        safety_sub(bus, topics::kSafetyStatus) {
    if (map != nullptr && !map->points.empty()) grid = occupancy_grid(*map, profile.frames.map);
    advertise();
    thread = std::thread([this] { loop(); });
  }
  ~Impl() {
    stop.store(true);
    thread.join();
  }

  // Before the thread starts, and on its thread when a restarted master needs to hear of us again.
  void advertise() {
    // roscpp registers a topic only when the process has no publisher on it yet: old ones first.
    for (ros::Publisher* p : {&pose_pub, &path_pub, &safety_pub, &scan_pub, &tf_pub, &map_pub}) p->shutdown();
    ros::NodeHandle nh;
    const std::string& prefix = profile.watch_prefix;
    pose_pub = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>(prefix + "/pose", 2);
    path_pub = nh.advertise<nav_msgs::Path>(prefix + "/path", 2);
    safety_pub = nh.advertise<std_msgs::String>(prefix + "/safety", 2);
    scan_pub = nh.advertise<sensor_msgs::LaserScan>(prefix + "/scan", 2);
    tf_pub = nh.advertise<tf2_msgs::TFMessage>("/tf", 8);
    if (grid) {
      map_pub = nh.advertise<nav_msgs::OccupancyGrid>(prefix + "/map", 1, true);  // latched
      map_pub.publish(*grid);
    }
  }

  // ROS time of a bus stamp: now minus its age.
  ros::Time ros_time_of(rt::Nanos stamp, rt::Nanos mono_now, const ros::Time& ros_now) const {
    const int64_t t = to_nanos(ros_now) - (mono_now - stamp);
    return to_ros_time(t);
  }

  void loop() {
    const auto period = std::chrono::duration<double>(1.0 / profile.watch_rate_hz);
    auto next = std::chrono::steady_clock::now();
    uint64_t epoch = master_epoch();
    while (!stop.load()) {
      if (master_epoch() != epoch) {
        epoch = master_epoch();
        advertise();
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      if (next < std::chrono::steady_clock::now()) next = std::chrono::steady_clock::now();  // skip, no burst
      std::this_thread::sleep_until(next);
      const rt::Nanos mono = rt::monotonic_now();
      const ros::Time now = ros::Time::now();
      odom_sub.update();
      const msgs::Odometry* odom = odom_sub.latest();
      if (odom != nullptr) {
        tf2_msgs::TFMessage tf;
        const Pose2 odom_pose{odom->x, odom->y, odom->theta};
        const ros::Time stamp = ros_time_of(odom->header.stamp_ns, mono, now);
        tf.transforms.push_back(transform(profile.frames.odom, profile.frames.base, odom_pose, stamp));
        // The laser sits at the centre. tf2 takes no leading '/', which the course's frame has.
        tf.transforms.push_back(transform(profile.frames.base, tf_name(profile.frames.laser), Pose2{}, stamp));
        pose_sub.update();
        if (const msgs::PoseEstimate* e = pose_sub.latest()) {
          // map -> odom such that map -> odom -> base_link is the estimate.
          const Pose2 estimate{e->x, e->y, e->theta};
          tf.transforms.push_back(
              transform(profile.frames.map, profile.frames.odom, compose(estimate, inverse(odom_pose)), stamp));
          geometry_msgs::PoseWithCovarianceStamped p;
          p.header.frame_id = profile.frames.map;
          p.header.stamp = ros_time_of(e->header.stamp_ns, mono, now);
          p.pose.pose.position.x = e->x;
          p.pose.pose.position.y = e->y;
          p.pose.pose.orientation = quaternion_of(e->theta);
          // (x, y, theta) 3x3 into ROS's (x, y, z, roll, pitch, yaw) 6x6.
          const int index[3] = {0, 1, 5};
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) p.pose.covariance[index[r] * 6 + index[c]] = e->covariance[r * 3 + c];
          pose_pub.publish(p);
        }
        tf_pub.publish(tf);
      }
      if (path_sub.update()) {
        const msgs::Path& in = *path_sub.latest();
        nav_msgs::Path out;
        out.header.frame_id = profile.frames.map;
        out.header.stamp = ros_time_of(in.header.stamp_ns, mono, now);
        for (uint32_t i = 0; i < in.count && i < msgs::Path::kMaxPoses; ++i) {
          geometry_msgs::PoseStamped ps;
          ps.header = out.header;
          ps.pose.position.x = in.poses[i].x;
          ps.pose.position.y = in.poses[i].y;
          ps.pose.orientation = quaternion_of(in.poses[i].theta);
          out.poses.push_back(ps);
        }
        path_pub.publish(out);
      }
      if (scan_sub.update()) {
        const msgs::LaserScan& in = *scan_sub.latest();
        to_ros_scan(in, scan);
        scan.header.frame_id = tf_name(profile.frames.laser);
        scan.header.stamp = ros_time_of(in.header.stamp_ns, mono, now);
        scan_pub.publish(scan);
      }
      if (safety_sub.update()) {
        const msgs::SafetyStatus& s = *safety_sub.latest();
        char text[160];
        std::snprintf(text, sizeof text, "%s (%s) clearance %.2f m command %.2f %.2f %.2f", msgs::to_string(s.state),
                      msgs::to_string(s.reason), s.min_clearance, s.vx, s.vy, s.w);
        std_msgs::String m;
        m.data = text;
        safety_pub.publish(m);
      }
    }
  }

  RobotProfile profile;
  rt::Subscriber<msgs::PoseEstimate> pose_sub;
  rt::Subscriber<msgs::Path> path_sub;
  rt::Subscriber<msgs::Odometry> odom_sub;
  rt::Subscriber<msgs::LaserScan> scan_sub;
  rt::Subscriber<msgs::SafetyStatus> safety_sub;
  ros::Publisher pose_pub, path_pub, safety_pub, tf_pub, map_pub, scan_pub;
  sensor_msgs::LaserScan scan;                  // reused: its ranges keep their capacity
  std::optional<nav_msgs::OccupancyGrid> grid;  // the known map, when there is one
  std::atomic<bool> stop{false};
  std::thread thread;
};

RosWatch::RosWatch(rt::Bus& bus, const RobotProfile& profile, const map::Map* map)
    : impl_(std::make_unique<Impl>(bus, profile, map)) {}
RosWatch::~RosWatch() = default;

}  // namespace pp::ros_link
