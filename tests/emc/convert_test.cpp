// The emc message mapping: what a course program reads is exactly what the sensor sent, and
// announcements name their cabinet.
#include "emc/convert.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

using namespace pp;

TEST_CASE("emc laser data: every range as sent, no-return values included", "[emc]") {
  msgs::LaserScan s{};
  s.header.stamp_ns = 12'500'000'000;
  s.angle_min = -2.0;
  s.angle_increment = 4.0 / 999.0;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = 1000;
  for (uint32_t i = 0; i < s.count; ++i) s.ranges[i] = 1.0f + 0.001f * static_cast<float>(i);
  s.ranges[0] = 0.0f;                                    // the course simulator's "no return"
  s.ranges[1] = 0.004f;                                  // below range_min
  s.ranges[2] = std::numeric_limits<float>::infinity();  // above range_max
  s.ranges[3] = std::numeric_limits<float>::quiet_NaN();
  ::emc::LaserData d;
  d.ranges.assign(3, 7.0f);  // whatever was there before is replaced
  pp::emc::to_laser_data(s, d);
  CHECK(d.range_min == static_cast<double>(0.01f));
  CHECK(d.range_max == 10.0);
  CHECK(d.angle_min == -2.0);
  CHECK(d.angle_increment == 4.0 / 999.0);
  CHECK(d.angle_max == Approx(2.0).margin(1e-12));
  CHECK(d.timestamp == 12.5);
  REQUIRE(d.ranges.size() == 1000u);
  CHECK(d.ranges[0] == 0.0f);
  CHECK(d.ranges[1] == 0.004f);
  CHECK(std::isinf(d.ranges[2]));
  CHECK(std::isnan(d.ranges[3]));
  for (uint32_t i = 4; i < 1000; ++i) REQUIRE(d.ranges[i] == s.ranges[i]);
}

TEST_CASE("emc laser data: an empty scan and a fill-up count", "[emc]") {
  msgs::LaserScan s{};
  s.angle_min = -1.0;
  s.angle_increment = 0.5;
  ::emc::LaserData d;
  pp::emc::to_laser_data(s, d);
  CHECK(d.ranges.empty());
  CHECK(d.angle_max == -1.0);
  s.count = 5;
  pp::emc::to_laser_data(s, d);
  CHECK(d.ranges.size() == 5u);
  CHECK(d.angle_max == 1.0);
}

TEST_CASE("emc odometry and control effort: passed through, stamps in seconds", "[emc]") {
  msgs::Odometry o{};
  o.header.stamp_ns = 3'000'000'001;
  o.x = 1.25;
  o.y = -0.5;
  o.theta = 3.0;
  ::emc::OdometryData d{};
  pp::emc::to_odometry_data(o, d);
  CHECK(d.x == 1.25);
  CHECK(d.y == -0.5);
  CHECK(d.a == 3.0);
  CHECK(d.timestamp == 3.000000001);

  msgs::BaseCommand c{};
  c.header.stamp_ns = 2'000'000'000;
  c.vx = 0.3;
  c.vy = -0.1;
  c.w = 0.6;
  ::emc::ControlEffort e{};
  pp::emc::to_control_effort(c, e);
  CHECK(e.x == 0.3);
  CHECK(e.y == -0.1);
  CHECK(e.th == 0.6);
  CHECK(e.timestamp == 2.0);
}

TEST_CASE("emc speech: the cabinet a sentence names", "[emc]") {
  CHECK(pp::emc::cabinet_named("I arrived at cabinet 4") == 4);
  CHECK(pp::emc::cabinet_named("Cabinet 12 reached") == 12);
  CHECK(pp::emc::cabinet_named("at CABINET#3") == 3);
  CHECK(pp::emc::cabinet_named("cabinet0") == 0);
  CHECK(pp::emc::cabinet_named("the cabinet is near, cabinet 6 it is") == 6);
  CHECK(pp::emc::cabinet_named("hello") == -1);
  CHECK(pp::emc::cabinet_named("cabinet") == -1);
  CHECK(pp::emc::cabinet_named("cabinet -2") == -1);
  CHECK(pp::emc::cabinet_named("") == -1);
}

TEST_CASE("emc speech: the announcement event", "[emc]") {
  const msgs::MissionEvent e = pp::emc::announcement("I arrived at cabinet 5", 42);
  CHECK(e.kind == msgs::MissionEventKind::announcement);
  CHECK(e.cabinet == 5);
  CHECK(e.header.stamp_ns == 42);
  CHECK(std::string(e.text) == "I arrived at cabinet 5");
  const std::string long_text(300, 'a');
  const msgs::MissionEvent cut = pp::emc::announcement(long_text, 0);
  CHECK(std::string(cut.text) == std::string(127, 'a'));
  CHECK(cut.cabinet == -1);
}
