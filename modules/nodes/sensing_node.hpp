// Sensing on the bus: validates every raw scan and odometry sample from the base and passes on only
// good data (sensing/scan, sensing/odom). Flagged data is counted, never passed on as good.
#pragma once

#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "sensing/odometry_interpreter.hpp"
#include "sensing/scan_interpreter.hpp"

namespace pp::nodes {

class SensingNode final : public rt::Task {
 public:
  SensingNode(rt::Bus& bus, rt::TaskSpec spec, const sensing::ScanParams& scan_params,
              const sensing::OdometryParams& odom_params);
  void step(rt::Nanos now) noexcept override;

  const sensing::ScanCounters& scan_counters() const noexcept { return scans_.counters(); }
  const sensing::OdometryCounters& odom_counters() const noexcept { return odometry_.counters(); }

 private:
  rt::Subscriber<msgs::LaserScan> raw_scan_;
  rt::Subscriber<msgs::Odometry> raw_odom_;
  rt::Publisher<msgs::LaserScan> scan_pub_;
  rt::Publisher<msgs::Odometry> odom_pub_;
  sensing::ScanInterpreter scans_;
  sensing::OdometryInterpreter odometry_;
  sensing::ScanPoints points_{};
};

}  // namespace pp::nodes
