// JSON via nlohmann::ordered_json so keys keep the order written here. Doubles are rounded to a
// fixed number of decimals first, so the text does not depend on noise in the last bits and two
// identical runs produce identical bytes.
#include "referee/report_json.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace pp::referee {
namespace {

using Json = nlohmann::ordered_json;

Json number(double v, int decimals = 6) {
  if (!std::isfinite(v)) return Json(nullptr);
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0.0) r = 0.0;  // no "-0.0"
  return Json(r);
}

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string to_json(const Report& r, bool include_wall_time) {
  Json j;
  j["mission"] = r.mission;
  j["success"] = r.success;
  j["cabinets_requested"] = r.cabinets_requested;
  j["cabinets_visited"] = r.cabinets_visited;
  Json visits = Json::array();
  for (const Visit& v : r.visits) {
    Json jv;
    jv["cabinet"] = v.cabinet;
    jv["t"] = number(v.t);
    jv["in_square"] = v.in_square;
    jv["heading_err_rad"] = number(v.heading_err_rad);
    jv["facing"] = v.facing;
    jv["accepted"] = v.accepted;
    jv["text"] = v.text;
    visits.push_back(jv);
  }
  j["visits"] = visits;
  Json talk = Json::array();
  for (const Talk& t : r.talk) talk.push_back({{"t", number(t.t)}, {"text", t.text}});
  j["talk"] = talk;
  j["sim_time_s"] = number(r.sim_time_s);
  j["wall_time_s"] = include_wall_time ? number(r.wall_time_s) : Json(nullptr);
  j["collisions"] = r.collisions;
  j["collisions_robot"] = r.collisions_robot;
  j["collisions_struck"] = r.collisions_struck;
  Json contacts = Json::array();
  for (const Contact& c : r.contacts) {
    contacts.push_back({{"t", number(c.t)},
                        {"object", c.object},
                        {"robot_speed_mps", number(c.robot_speed_mps)},
                        {"kind", c.kind},
                        {"pose", {number(c.pose.x), number(c.pose.y), number(c.pose.theta)}}});
  }
  j["contacts"] = contacts;
  j["min_clearance_m"] = number(r.min_clearance_m);
  j["max_speed_mps"] = number(r.max_speed_mps);
  j["max_turn_rps"] = number(r.max_turn_rps);
  j["longest_idle_s"] = number(r.longest_idle_s);
  Json loc;
  loc["samples"] = r.localization.samples;
  loc["converged"] = r.localization.converged;
  loc["convergence_time_s"] = number(r.localization.convergence_time_s);
  loc["rmse_m"] = number(r.localization.rmse_m);
  loc["max_err_m"] = number(r.localization.max_err_m);
  loc["rmse_heading_rad"] = number(r.localization.rmse_heading_rad);
  loc["longest_lost_s"] = number(r.localization.longest_lost_s);
  j["localization"] = loc;
  j["first_collision_t"] = number(r.first_collision_t);
  j["min_clearance_t"] = number(r.min_clearance_t);
  j["min_clearance_pose"] = {number(r.min_clearance_pose.x), number(r.min_clearance_pose.y),
                             number(r.min_clearance_pose.theta)};
  j["mission_done_t"] = number(r.mission_done_t);
  j["time_limit_s"] = number(r.time_limit_s);
  j["failures"] = r.failures;
  return j.dump(2) + "\n";
}

std::string summary(const Report& r) {
  std::string s = r.mission + ": " + (r.success ? "SUCCESS" : "FAILURE") + " after " + fmt(r.sim_time_s, 1) +
                  " s simulated (" + fmt(r.wall_time_s, 2) + " s wall)\n";
  s += "  collisions " + std::to_string(r.collisions);
  if (r.collisions > 0)
    s += " (robot " + std::to_string(r.collisions_robot) + ", struck " + std::to_string(r.collisions_struck) + ")";
  s += ", min clearance " + fmt(r.min_clearance_m, 3) + " m, max speed " + fmt(r.max_speed_mps, 3) + " m/s, max turn " +
       fmt(r.max_turn_rps, 3) + " rad/s, longest idle " + fmt(r.longest_idle_s, 1) + " s\n";
  if (r.mission == "hospital") {
    s += "  cabinets requested [";
    for (size_t i = 0; i < r.cabinets_requested.size(); ++i)
      s += (i ? " " : "") + std::to_string(r.cabinets_requested[i]);
    s += "], arrival claims:\n";
    for (const Visit& v : r.visits)
      s += "    " + fmt(v.t, 1) + " s cabinet " + std::to_string(v.cabinet) +
           (v.in_square ? " in square" : " NOT in square") + ", heading error " +
           fmt(v.heading_err_rad * 180.0 / 3.14159265358979323846, 1) + " deg" +
           (v.accepted ? " - accepted" : " - rejected") + "\n";
    if (!r.talk.empty())
      s += "  talk (not judged): " + std::to_string(r.talk.size()) + " line(s), first \"" + r.talk[0].text + "\"\n";
  }
  if (!std::isnan(r.mission_done_t)) s += "  mission done at " + fmt(r.mission_done_t, 1) + " s\n";
  if (r.localization.samples > 0)
    s += "  localization: converged at " + fmt(r.localization.convergence_time_s, 1) + " s, rmse " +
         fmt(r.localization.rmse_m, 3) + " m, max " + fmt(r.localization.max_err_m, 3) + " m, heading rmse " +
         fmt(r.localization.rmse_heading_rad, 3) + " rad, longest lost " + fmt(r.localization.longest_lost_s, 1) +
         " s\n";
  for (const std::string& f : r.failures) s += "  failed: " + f + "\n";
  return s;
}

}  // namespace pp::referee
