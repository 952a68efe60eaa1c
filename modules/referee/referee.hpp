// The referee: judges a run from ground truth only, never from the controller's belief. The bus
// node feeds it the true pose and twist, the footprint's clearance and the contact flag from the
// simulator, the robot's announcements, and (for statistics only) the localization estimate.
//
// Rules (pico-facts.md, issue 3):
// - collision: a rising edge of (collision || clearance_m <= 0); every run fails on one.
// - idle ("no sensible movement"): translational speed < 0.02 m/s and |w| < 0.05 rad/s; the
//   longest continuous idle interval, from the first idle sample to the last, counted until the
//   mission is done. More than 30 s (course rule) fails the run.
// - escape: success once all four footprint corners are strictly on the far side of the finish
//   line (the infinite line through finish_line; far = not the side the first observed pose is on)
//   within time_limit_s and without collision.
// - hospital: an announcement is an arrival claim when it names cabinet N with an arrival word
//   ("arrived", "reached", "at cabinet N"), when it names N while the robot stands in N's visit
//   square, or when it has an arrival word and names no cabinet (then it claims the cabinet whose
//   square the robot is in, if any). Everything else ("Pico ready", "Next cabinet 1") is talk:
//   recorded, never judged. Every claim must be the next requested cabinet, with the robot centre
//   in that cabinet's visit square (boundary included) and its heading within 10 degrees of
//   facing the cabinet (facing = -outward); success when all requested cabinets were accepted in
//   order, nothing else was claimed, within time_limit_s, without collision and idle <= 30 s.
// - drive: success = no collision.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"
#include "referee/report.hpp"
#include "scenario/scenario.hpp"

namespace pp::referee {

constexpr double kIdleSpeed = 0.02;     // m/s
constexpr double kIdleTurnRate = 0.05;  // rad/s
constexpr double kMaxIdleS = 30.0;      // course rule
constexpr double kLostError = 0.10;     // m: an estimate further off than this is lost
constexpr double kFacingToleranceRad = 10.0 * kPi / 180.0;

constexpr std::size_t kMaxContacts = 256;  // contacts listed in the report (all are counted)

// What the simulator knows of a contact at its onset: what was touched, and whether the robot's own
// motion closed the gap. Callers that cannot tell leave the defaults (counted as the robot's).
struct ContactInfo {
  const char* object = "unknown";
  bool robot_moving_towards = true;
  // How fast the robot was driving into it (the base stops the true motion at contact, so the
  // sample's own twist may already be zero); NaN: the sample's speed.
  double robot_speed_mps = NAN;
};

class Referee {
 public:
  Referee(const map::Map& map, const scenario::Scenario& scenario);

  // One sample of the truth: pose (map frame), twist (robot frame), the footprint's minimum
  // clearance and whether it touched anything since the previous sample. No allocation.
  // `contact` describes a contact onset (collision true after a sample without).
  void observe(int64_t t_ns, const Pose2& truth, double vx, double vy, double w, double clearance_m, bool collision,
               const ContactInfo& contact = {}) noexcept;
  // The robot said `text`, which names `cabinet` (-1 when it names none); truth = true pose at
  // that moment. A claim becomes a Visit, anything else Talk (rules above).
  void announce(int64_t t_ns, int cabinet, const Pose2& truth, const std::string& text);
  // The localization's estimate at t_ns against the truth at the same moment. No allocation.
  void estimate(int64_t t_ns, const Pose2& truth, const Pose2& estimate, bool converged) noexcept;

  // Wall time of the run as the runner measured it; otherwise report() uses the time since
  // construction.
  void set_wall_time_s(double seconds) noexcept { wall_time_s_ = seconds; }

  Report report() const;
  // Contact onsets so far (cheap; no allocation), so a node can tell that observe() saw a new one.
  uint64_t contact_onsets() const noexcept { return static_cast<uint64_t>(collisions_); }
  // Arrival claims so far and the latest one (nullptr before the first): talk adds none.
  std::size_t claims() const noexcept { return visits_.size(); }
  const Visit* last_claim() const noexcept { return visits_.empty() ? nullptr : &visits_.back(); }
  // When the mission was judged done (s), NaN until then; cheaper than report() in a loop.
  double mission_done_t() const noexcept { return mission_done_t_; }

 private:
  bool mission_done() const noexcept { return mission_done_t_ == mission_done_t_; }  // not NaN
  bool escaped(const Pose2& truth) const noexcept;

  scenario::Mission mission_;
  std::vector<int> requested_;
  std::vector<map::Cabinet> cabinets_;
  bool has_finish_ = false;
  Segment finish_{};
  double time_limit_s_;
  std::chrono::steady_clock::time_point started_;
  double wall_time_s_ = -1.0;

  bool observed_ = false;
  double start_side_ = 1.0;
  double sim_time_s_ = 0.0;
  bool in_contact_ = false;
  int collisions_ = 0;
  int collisions_robot_ = 0;
  std::vector<Contact> contacts_;  // reserved kMaxContacts
  double first_collision_t_ = NAN;
  double min_clearance_ = INFINITY;
  double min_clearance_t_ = NAN;
  Pose2 min_clearance_pose_{};
  double max_speed_ = 0.0, max_turn_ = 0.0;
  bool idle_ = false;
  double idle_since_ = 0.0;
  double longest_idle_ = 0.0;
  double mission_done_t_ = NAN;

  std::vector<Visit> visits_;
  std::vector<Talk> talk_;
  size_t next_cabinet_ = 0;

  LocalizationStats loc_;
  bool lost_ = false;
  double lost_since_ = 0.0;
  double loc_sum_sq_ = 0.0, loc_sum_sq_heading_ = 0.0;
};

// The referee's own visit geometry, from the front segment (shape.sides[0]) and `outward`:
// p is in the square of side front_length in front of the front (boundary included).
bool in_square(const map::Cabinet& cabinet, Vec2 p) noexcept;
// Whether `text` says the robot has arrived: "arrived", "reached" or "at cabinet" (any case).
bool arrival_words(const std::string& text) noexcept;
// Heading error to facing the cabinet (heading atan2(-outward)), wrapped to (-pi, pi].
double facing_error(const map::Cabinet& cabinet, const Pose2& truth) noexcept;

}  // namespace pp::referee
