// After World::create nothing the bus node calls per cycle allocates: advance_to, command, scan,
// odometry, ground_truth, clearance, consume_contact (with every kind of object and fault active).
#include <catch2/catch.hpp>

#include "../support/allocation_counter.hpp"
#include "sim/synthetic_maps.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;
using pp::test::g_allocations;
using pp::test::g_counting;

TEST_CASE("the per-cycle calls do not allocate", "[sim][realtime]") {
  const map::Map m = hospital_like();
  scenario::Scenario sc = drive_scenario({3.55, -0.2, 1.57});
  scenario::Box b;
  b.pose = {3.3, 2.0, 0.0};
  sc.boxes.push_back(b);
  scenario::Actor a;
  a.init_pose = {3.9, 1.0, 0.0};
  a.final_pose = {3.9, 3.0, 0.0};
  a.repeat = true;
  a.trigger_radius = 5.0;
  sc.actors.push_back(a);
  scenario::Person q;
  q.waypoints = {{3.2, 4.0}, {3.8, 5.0}};
  sc.people.push_back(q);
  scenario::DoorEvent d;
  d.index = 0;
  d.closed_from_s = 1.0;
  sc.doors.push_back(d);
  for (auto kind : {scenario::FaultKind::frozen_scan, scenario::FaultKind::bad_ranges, scenario::FaultKind::odom_jump,
                    scenario::FaultKind::wheel_slip, scenario::FaultKind::person_in_front,
                    scenario::FaultKind::box_in_path, scenario::FaultKind::laser_dropout}) {
    scenario::Fault f;
    f.kind = kind;
    f.from_s = 1.0 + static_cast<int>(kind) * 0.5;
    f.to_s = f.from_s + 0.4;
    f.magnitude = 0.3;
    sc.faults.push_back(f);
  }
  SimParams p;
  p.odom_noise_xy = 0.01;
  p.odom_noise_theta = 0.01;
  World w = make_world(m, sc, p);
  msgs::LaserScan scan;
  msgs::Odometry odom;
  msgs::GroundTruth truth;
  g_allocations = 0;
  g_counting = true;
  void* probe = ::operator new(16);  // the counter is live (a direct call is never elided)
  ::operator delete(probe);
  REQUIRE(g_allocations == 1);
  g_allocations = 0;
  double sum = 0.0;
  for (int64_t t = 0; t < 8 * kSec; t += 10 * kMs) {
    w.command(0.2, 0.05, 0.1, t);
    w.advance_to(t);
    if (t % (30 * kMs) == 0) {
      if (w.scan(t, scan)) sum += scan.ranges[500];
      w.odometry(t, odom);
    }
    w.ground_truth(truth);
    sum += w.clearance() + (w.consume_contact() ? 1.0 : 0.0);
  }
  g_counting = false;
  CHECK(g_allocations == 0);
  CHECK(sum != 0.0);
}
