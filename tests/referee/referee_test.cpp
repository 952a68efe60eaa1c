// Referee verdicts on crafted trajectories: collisions, visit squares, facing, order, the escape
// line, idle time, localization statistics, and the report JSON's shape.
#include "referee/referee.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "referee/report_json.hpp"
#include "sim/map_builder.hpp"

using namespace pp;
using namespace pp::referee;

namespace {

constexpr int64_t kMs = 1'000'000;

int64_t at(double s) { return static_cast<int64_t>(std::llround(s * 1e9)); }

// Cabinet 0: front x = 0.6, |y| <= 0.2, facing +x (square x in [0.6, 1.0]); cabinet 1: front
// y = 2.0, x in [2, 2.4], facing -y (square y in [1.6, 2.0]).
map::Map cabinets_map() {
  return sim::MapBuilder()
      .room(-1, -1, 4, 4)
      .cabinet({{0.6, -0.2}, {0.6, 0.2}, {0.2, 0.2}, {0.2, -0.2}})
      .cabinet({{2.0, 2.0}, {2.4, 2.0}, {2.4, 2.4}, {2.0, 2.4}})
      .build();
}

scenario::Scenario hospital(std::vector<int> order) {
  scenario::Scenario s;
  s.mission = scenario::Mission::hospital;
  s.cabinets = std::move(order);
  s.time_limit_s = 600;
  return s;
}

// A short moving trajectory so that nothing is idle.
void drive(Referee& r, double from_s, double to_s, double clearance = 0.5) {
  for (double t = from_s; t < to_s - 1e-9; t += 0.1) r.observe(at(t), {t, 0.0, 0.0}, 0.3, 0.0, 0.0, clearance, false);
}

}  // namespace

TEST_CASE("visit geometry: in the square, facing within 10 degrees", "[referee]") {
  const map::Map m = cabinets_map();
  const map::Cabinet& c0 = m.cabinets[0];
  CHECK(in_square(c0, {0.8, 0.0}));
  CHECK(in_square(c0, {1.0, 0.2}));  // corner, boundary included
  CHECK(in_square(c0, {0.6, -0.2}));
  CHECK_FALSE(in_square(c0, {1.001, 0.0}));
  CHECK_FALSE(in_square(c0, {0.8, 0.201}));
  CHECK_FALSE(in_square(c0, {0.4, 0.0}));  // inside the cabinet
  CHECK(facing_error(c0, {0.8, 0.0, kPi}) == Approx(0.0).margin(1e-12));
  CHECK(facing_error(c0, {0.8, 0.0, -kPi + 0.1}) == Approx(0.1).margin(1e-12));
  CHECK(facing_error(c0, {0.8, 0.0, kPi - 0.1}) == Approx(-0.1).margin(1e-12));
  const map::Cabinet& c1 = m.cabinets[1];
  CHECK(in_square(c1, {2.2, 1.8}));
  CHECK_FALSE(in_square(c1, {2.2, 2.2}));
  CHECK(facing_error(c1, {2.2, 1.8, kPi / 2}) == Approx(0.0).margin(1e-12));
}

TEST_CASE("hospital: accepted visits in order succeed", "[referee]") {
  const map::Map m = cabinets_map();
  Referee r(m, hospital({0, 1}));
  drive(r, 0.0, 5.0);
  r.announce(at(5.0), 0, {0.8, 0.1, kPi - 9.9 * kPi / 180}, "I arrived at cabinet 0");
  drive(r, 5.0, 10.0);
  r.announce(at(10.0), 1, {2.3, 1.65, kPi / 2 + 9.9 * kPi / 180}, "I arrived at cabinet 1");
  drive(r, 10.0, 12.0);
  const Report rep = r.report();
  INFO(summary(rep));
  CHECK(rep.success);
  CHECK(rep.cabinets_visited == std::vector<int>{0, 1});
  REQUIRE(rep.visits.size() == 2u);
  CHECK(rep.visits[0].in_square);
  CHECK(rep.visits[0].facing);
  CHECK(rep.visits[0].accepted);
  CHECK(rep.visits[0].heading_err_rad == Approx(-9.9 * kPi / 180).margin(1e-12));
  CHECK(rep.visits[1].t == 10.0);
  CHECK(rep.mission_done_t == 10.0);
  CHECK(rep.failures.empty());
}

TEST_CASE("hospital: not facing, not in the square, wrong order -> failure", "[referee]") {
  const map::Map m = cabinets_map();
  SECTION("heading 10.1 degrees off") {
    Referee r(m, hospital({0}));
    drive(r, 0.0, 5.0);
    r.announce(at(5.0), 0, {0.8, 0.0, kPi + 10.1 * kPi / 180}, "cabinet 0");
    const Report rep = r.report();
    CHECK_FALSE(rep.success);
    CHECK(rep.visits[0].in_square);
    CHECK_FALSE(rep.visits[0].facing);
    CHECK(rep.visits[0].heading_err_rad == Approx(10.1 * kPi / 180).margin(1e-12));
    CHECK(rep.cabinets_visited.empty());
    REQUIRE(rep.failures.size() == 2u);
    CHECK(rep.failures[0].find("not facing") != std::string::npos);
    CHECK(rep.failures[1].find("visited 0 of 1") != std::string::npos);
  }
  SECTION("outside the square") {
    Referee r(m, hospital({0}));
    drive(r, 0.0, 5.0);
    r.announce(at(5.0), 0, {1.05, 0.0, kPi}, "I arrived at cabinet 0");
    const Report rep = r.report();
    CHECK_FALSE(rep.success);
    CHECK_FALSE(rep.visits[0].in_square);
    CHECK(rep.failures[0].find("not in the square") != std::string::npos);
  }
  SECTION("right places, wrong order") {
    Referee r(m, hospital({0, 1}));
    drive(r, 0.0, 5.0);
    r.announce(at(5.0), 1, {2.2, 1.8, kPi / 2}, "cabinet 1");
    r.announce(at(8.0), 0, {0.8, 0.0, kPi}, "cabinet 0");
    const Report rep = r.report();
    CHECK_FALSE(rep.success);
    CHECK(rep.cabinets_visited == std::vector<int>{1, 0});  // valid visits, but not as requested
    CHECK_FALSE(rep.visits[0].accepted);
    CHECK(rep.visits[1].accepted);  // 0 was due then
    CHECK(rep.failures[0].find("out of order (cabinet 0 was due)") != std::string::npos);
  }
  SECTION("an extra announcement after the last cabinet") {
    Referee r(m, hospital({0}));
    drive(r, 0.0, 5.0);
    r.announce(at(5.0), 0, {0.8, 0.0, kPi}, "cabinet 0");
    r.announce(at(6.0), 1, {2.2, 1.8, kPi / 2}, "cabinet 1");
    CHECK_FALSE(r.report().success);
  }
}

TEST_CASE("collisions: rising edges of contact, from the flag or zero clearance", "[referee]") {
  const map::Map m = cabinets_map();
  scenario::Scenario s;
  s.mission = scenario::Mission::drive;
  Referee r(m, s);
  drive(r, 0.0, 1.0, 0.3);
  r.observe(at(1.0), {}, 0.0, 0.0, 0.0, 0.0001, true);
  r.observe(at(1.1), {}, 0.0, 0.0, 0.0, 0.0001, true);  // the same contact
  r.observe(at(1.2), {}, 0.2, 0.0, 0.0, 0.02, false);
  r.observe(at(1.3), {}, 0.2, 0.0, 0.0, 0.0, false);  // touching, flag or not
  r.observe(at(1.4), {}, 0.2, 0.0, 0.0, 0.1, false);
  const Report rep = r.report();
  CHECK(rep.collisions == 2);
  CHECK(rep.first_collision_t == 1.0);
  CHECK(rep.min_clearance_m == 0.0);
  CHECK_FALSE(rep.success);
  scenario::Scenario ok;
  ok.mission = scenario::Mission::drive;
  Referee clean(m, ok);
  drive(clean, 0.0, 3.0, 0.07);
  const Report c = clean.report();
  CHECK(c.success);
  CHECK(c.collisions == 0);
  CHECK(c.min_clearance_m == 0.07);
  CHECK(c.max_speed_mps == 0.3);
}

TEST_CASE("escape: success only once the whole footprint is past the line", "[referee]") {
  const map::Map m = cabinets_map();
  scenario::Scenario s;
  s.mission = scenario::Mission::escape;
  s.finish_line = Segment{{4.0, 1.0}, {4.0, 2.2}};
  s.time_limit_s = 300;
  auto run = [&](Pose2 end) {
    Referee r(m, s);
    for (double t = 0.0; t < 10.0; t += 0.1) r.observe(at(t), {1.0 + 0.3 * t, 1.5, end.theta}, 0.3, 0, 0, 0.4, false);
    r.observe(at(10.0), end, 0.3, 0.0, 0.0, 0.4, false);
    return r.report();
  };
  CHECK_FALSE(run({4.05, 1.5, 0.0}).success);  // corners at x = 3.95
  CHECK_FALSE(run({4.1, 1.5, 0.0}).success);   // back corners exactly on the line: not past
  CHECK(run({4.11, 1.5, 0.0}).success);
  CHECK_FALSE(run({4.19, 1.5, kPi / 2}).success);  // turned: the long side is across, 0.2 back
  const Report ok = run({4.21, 1.5, kPi / 2});
  CHECK(ok.success);
  CHECK(ok.mission_done_t == 10.0);
  // The line extends beyond its segment: past it anywhere counts.
  CHECK(run({4.3, 5.0, 0.0}).success);
  // A collision on the way fails the run.
  Referee r(m, s);
  r.observe(at(0.0), {1.0, 1.5, 0.0}, 0.3, 0, 0, 0.4, false);
  r.observe(at(1.0), {2.0, 1.5, 0.0}, 0.0, 0, 0, 0.0, true);
  r.observe(at(2.0), {4.5, 1.5, 0.0}, 0.3, 0, 0, 0.4, false);
  CHECK_FALSE(r.report().success);
}

TEST_CASE("idle: the longest interval without sensible movement", "[referee]") {
  const map::Map m = cabinets_map();
  scenario::Scenario s = hospital({0});
  Referee r(m, s);
  for (int k = 0; k <= 600; ++k) {  // 0 .. 60 s at 10 Hz
    const double t = k * 0.1;
    double v = 0.3, w = 0.0;
    if (t >= 10.0 - 1e-9 && t < 22.5 - 1e-9) v = 0.019;           // idle 10.0 .. 22.4
    if (t >= 30.0 - 1e-9 && t < 40.0 - 1e-9) v = 0.0, w = 0.06;   // turning is movement
    if (t >= 45.0 - 1e-9 && t < 50.0 - 1e-9) v = 0.0, w = 0.049;  // idle 45.0 .. 49.9
    r.observe(at(t), {}, v, 0.0, w, 0.5, false);
  }
  CHECK(r.report().longest_idle_s == Approx(12.4).margin(1e-9));
  // Idle for more than 30 s fails; idle after the mission is done does not count.
  Referee lazy(m, s);
  for (int k = 0; k <= 320; ++k) lazy.observe(at(k * 0.1), {}, 0.0, 0.0, 0.0, 0.5, false);
  lazy.announce(at(32.0), 0, {0.8, 0.0, kPi}, "cabinet 0");
  CHECK(lazy.report().longest_idle_s == Approx(32.0).margin(1e-9));
  CHECK_FALSE(lazy.report().success);
  Referee done(m, s);
  drive(done, 0.0, 5.0);
  done.announce(at(5.0), 0, {0.8, 0.0, kPi}, "cabinet 0");
  for (int k = 50; k <= 1000; ++k) done.observe(at(k * 0.1), {}, 0.0, 0.0, 0.0, 0.5, false);
  CHECK(done.report().longest_idle_s == 0.0);
  CHECK(done.report().success);
}

TEST_CASE("localization statistics from the first converged estimate on", "[referee]") {
  const map::Map m = cabinets_map();
  Referee r(m, hospital({0}));
  r.estimate(at(1.0), {}, {5.0, 5.0, 1.0}, false);  // before convergence: ignored
  r.estimate(at(2.0), {1.0, 1.0, 0.0}, {1.1, 1.0, 0.1}, true);
  r.estimate(at(3.0), {1.0, 1.0, 3.1}, {1.0, 1.2, 3.0 - 2 * kPi}, false);  // counted; heading error wraps to -0.1
  const LocalizationStats l = r.report().localization;
  CHECK(l.converged);
  CHECK(l.convergence_time_s == 2.0);
  CHECK(l.samples == 2u);
  CHECK(l.rmse_m == Approx(std::sqrt((0.01 + 0.04) / 2)).margin(1e-12));
  CHECK(l.max_err_m == Approx(0.2).margin(1e-12));
  CHECK(l.rmse_heading_rad == Approx(0.1).margin(1e-9));
}

TEST_CASE("report JSON: keys in a fixed order, rounded numbers, null for unknown", "[referee][json]") {
  const map::Map m = cabinets_map();
  Referee r(m, hospital({0}));
  drive(r, 0.0, 5.0);
  r.announce(at(5.0), 0, {0.8, 0.0, kPi + 1e-9}, "I arrived at cabinet 0");
  r.set_wall_time_s(1.25);
  const Report rep = r.report();
  const std::string text = to_json(rep);
  const auto j = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys;
  for (const auto& it : j.items()) keys.push_back(it.key());
  const std::vector<std::string> expected = {"mission",
                                             "success",
                                             "cabinets_requested",
                                             "cabinets_visited",
                                             "visits",
                                             "talk",
                                             "sim_time_s",
                                             "wall_time_s",
                                             "collisions",
                                             "collisions_robot",
                                             "collisions_struck",
                                             "contacts",
                                             "min_clearance_m",
                                             "max_speed_mps",
                                             "max_turn_rps",
                                             "longest_idle_s",
                                             "localization",
                                             "first_collision_t",
                                             "min_clearance_t",
                                             "min_clearance_pose",
                                             "mission_done_t",
                                             "time_limit_s",
                                             "failures"};
  CHECK(keys == expected);
  std::vector<std::string> visit_keys;
  for (const auto& it : j["visits"][0].items()) visit_keys.push_back(it.key());
  CHECK(visit_keys ==
        std::vector<std::string>{"cabinet", "t", "in_square", "heading_err_rad", "facing", "accepted", "text"});
  CHECK(j["mission"] == "hospital");
  CHECK(j["success"] == true);
  CHECK(j["wall_time_s"] == 1.25);
  CHECK(j["visits"][0]["heading_err_rad"] == 0.0);  // 1e-9 rounds to 0 (6 decimals)
  CHECK(j["first_collision_t"].is_null());
  CHECK(j["localization"]["rmse_m"].is_null());
  CHECK(j["localization"]["samples"] == 0);
  CHECK(to_json(rep, false).find("\"wall_time_s\": null") != std::string::npos);
  CHECK(summary(rep).find("hospital: SUCCESS") == 0);
}

TEST_CASE("hospital: talk is not a claim; a claim outside the square still fails", "[referee]") {
  const map::Map m = cabinets_map();
  Referee r(m, hospital({0, 1}));
  drive(r, 0.0, 12.0);
  const Pose2 start{1.5, 1.0, 0.0};  // in no visit square
  r.announce(at(0.5), -1, start, "Pico ready");
  r.announce(at(1.0), 0, start, "I will visit cabinets 0 and 1");  // names 0, but no arrival
  r.announce(at(1.5), 0, start, "Next cabinet 0");
  CHECK(r.claims() == 0u);  // talk adds no claim (a picture marks claims only)
  CHECK(r.last_claim() == nullptr);
  r.announce(at(5.0), -1, {0.8, 0.0, kPi}, "Reached cabinet");  // no number: the square it is in
  r.announce(at(10.0), 1, {2.2, 1.8, kPi / 2}, "cabinet 1");    // names 1 while in 1's square
  REQUIRE(r.claims() == 2u);
  CHECK(r.last_claim()->cabinet == 1);
  CHECK(r.mission_done_t() == 10.0);
  Report rep = r.report();
  INFO(summary(rep));
  CHECK(rep.success);
  REQUIRE(rep.talk.size() == 3u);
  CHECK(rep.talk[0].text == "Pico ready");
  CHECK(rep.talk[1].t == 1.0);
  REQUIRE(rep.visits.size() == 2u);
  CHECK(rep.visits[0].cabinet == 0);
  CHECK(rep.visits[0].accepted);
  CHECK(rep.visits[1].accepted);
  CHECK(to_json(rep).find("\"talk\"") != std::string::npos);

  Referee wrong(m, hospital({0}));
  drive(wrong, 0.0, 5.0);
  wrong.announce(at(2.0), 0, start, "I arrived at cabinet 0");  // an arrival claim away from it
  wrong.announce(at(3.0), -1, start, "Reached cabinet");        // no square here: no cabinet
  rep = wrong.report();
  CHECK_FALSE(rep.success);
  REQUIRE(rep.visits.size() == 2u);
  CHECK(rep.failures[0].find("not in the square") != std::string::npos);
  CHECK(rep.failures[1].find("no such cabinet") != std::string::npos);
  CHECK(rep.talk.empty());
}

TEST_CASE("arrival words", "[referee]") {
  CHECK(arrival_words("I arrived at cabinet 4"));
  CHECK(arrival_words("REACHED cabinet"));
  CHECK(arrival_words("Now at cabinet 2"));
  CHECK_FALSE(arrival_words("Next cabinet 1"));
  CHECK_FALSE(arrival_words("I will visit cabinets 1 3 0 and 2"));
  CHECK_FALSE(arrival_words("Pico ready"));
}
