// The world's construction (validation, random start) and its step: base velocity, wheel
// distortion, contact-safe motion, moving objects, faults; plus the laser and odometry sensors.
#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "sim/ray.hpp"

namespace pp::sim {
namespace {

using scenario::FaultKind;

// Constant twist (robot frame) over dt: the exact arc. Heading is wrapped only when it leaves
// (-pi, pi], so pure translation keeps it bit for bit.
Pose2 integrate(const Pose2& p, const Twist& v, double dt) noexcept {
  const double a = v.w * dt;
  double dx, dy;
  if (std::abs(a) < 1e-12) {
    dx = v.vx * dt;
    dy = v.vy * dt;
  } else {
    const double s = std::sin(a);
    const double h = std::sin(0.5 * a);
    const double c1 = 2.0 * h * h;  // 1 - cos(a), without cancellation
    dx = (s * v.vx - c1 * v.vy) / v.w;
    dy = (c1 * v.vx + s * v.vy) / v.w;
  }
  const Vec2 d = rotate({dx, dy}, p.theta);
  double theta = p.theta + a;
  if (theta > kPi || theta <= -kPi) theta = wrap_angle(theta);
  return {p.x + d.x, p.y + d.y, theta};
}

bool moving(const Twist& v) noexcept { return v.vx != 0.0 || v.vy != 0.0 || v.w != 0.0; }

// Crossing-number test against a polygon given by its sides.
bool inside(const map::Polygon& poly, Vec2 p) noexcept {
  bool in = false;
  for (const Segment& s : poly.sides) {
    if ((s.a.y > p.y) != (s.b.y > p.y)) {
      const double x = s.a.x + (p.y - s.a.y) / (s.b.y - s.a.y) * (s.b.x - s.a.x);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

std::string where(const scenario::Scenario& sc) {
  return "scenario " + (sc.source.empty() ? std::string("(text)") : sc.source);
}

}  // namespace

Result<World> World::create(const map::Map& map, const scenario::Scenario& scenario, const SimParams& p) {
  const std::string src = where(scenario);
  if (p.substep_ns <= 0) return Error{"sim params: substep_ns must be > 0"};
  if (p.beams < 1 || p.beams > static_cast<int>(msgs::LaserScan::kMaxBeams))
    return Error{"sim params: beams must be in [1, " + std::to_string(msgs::LaserScan::kMaxBeams) + "]"};
  if (!(p.range_min >= 0.0 && p.range_max > p.range_min)) return Error{"sim params: need 0 <= range_min < range_max"};
  if (!(p.angle_max >= p.angle_min)) return Error{"sim params: need angle_min <= angle_max"};
  if (!(p.grid_cell_m > 0.0)) return Error{"sim params: grid_cell_m must be > 0"};
  if (!(p.dead_man_s >= 0.0)) return Error{"sim params: dead_man_s must be >= 0"};
  if (!(p.wheel_factor_max >= 0.0 && p.wheel_factor_max < 0.5))
    return Error{"sim params: wheel_factor_max must be in [0, 0.5)"};
  if (!(p.wheel_distance_m > 0.0)) return Error{"sim params: wheel_distance_m must be > 0"};
  if (!(p.range_noise_sigma >= 0.0) || !(p.odom_noise_xy >= 0.0) || !(p.odom_noise_theta >= 0.0))
    return Error{"sim params: noise sigmas must be >= 0"};

  for (size_t i = 0; i < scenario.doors.size(); ++i) {
    const int d = scenario.doors[i].index;
    if (d < 0 || d >= static_cast<int>(map.doors.size()))
      return Error{src + ": doors[" + std::to_string(i) + "].index = " + std::to_string(d) + " but the map has " +
                   std::to_string(map.doors.size()) + " doors"};
  }
  for (size_t i = 0; i < scenario.boxes.size(); ++i)
    if (!(scenario.boxes[i].length > 0.0 && scenario.boxes[i].width > 0.0))
      return Error{src + ": boxes[" + std::to_string(i) + "]: length and width must be > 0"};
  for (size_t i = 0; i < scenario.actors.size(); ++i) {
    const auto& a = scenario.actors[i];
    if (!(a.length > 0.0 && a.width > 0.0 && a.velocity >= 0.0 && a.trigger_radius >= 0.0))
      return Error{src + ": actors[" + std::to_string(i) +
                   "]: length, width must be > 0, velocity and trigger_radius >= 0"};
  }
  for (size_t i = 0; i < scenario.people.size(); ++i) {
    const auto& q = scenario.people[i];
    if (q.waypoints.empty()) return Error{src + ": people[" + std::to_string(i) + "].waypoints is empty"};
    if (!(q.radius > 0.0 && q.velocity >= 0.0))
      return Error{src + ": people[" + std::to_string(i) + "]: radius must be > 0 and velocity >= 0"};
  }
  if (scenario.random_start && !map.start_area)
    return Error{src + ": start: random needs a start_area in map " + map.source};

  World w(map, scenario, p);
  Result<bool> ok = w.init(map, scenario);
  if (!ok) return Error{ok.error()};
  return w;
}

World::World(const map::Map& map, const scenario::Scenario& scenario, const SimParams& params)
    : params_(params), base_(params) {
  // Walls and cabinets; on a grid map the outline of its occupied cells, so a beam stops at the
  // first occupied cell's edge (ray casting into the grid, exactly).
  grid_.build(map::static_segments(map), params_.grid_cell_m, 1.0);

  std::mt19937_64 master(scenario.seed);
  rng_start_ = Rng(master());
  rng_laser_ = Rng(master());
  rng_wheels_ = Rng(master());
  rng_odom_ = Rng(master());
  rng_faults_ = Rng(master());
  substep_ns_ = params_.substep_ns;
}

// Long on purpose: the world built in one order (doors, boxes, actors, people, faults, the beam
// table, drift, the start pose), which is also the order of its random draws, so a seed reproduces
// the world; it runs once, at start-up.
// NOLINTNEXTLINE(readability-function-size)
Result<bool> World::init(const map::Map& map, const scenario::Scenario& scenario) {
  // Doors: outline, bounding circle (for ray culling), schedule.
  for (size_t i = 0; i < map.doors.size(); ++i) {
    Door d;
    d.sides = map.doors[i].sides;
    Vec2 c{};
    for (const Segment& s : d.sides) c = c + s.a;
    if (!d.sides.empty()) c = (1.0 / d.sides.size()) * c;
    d.centre = c;
    for (const Segment& s : d.sides) d.radius = std::max({d.radius, norm(s.a - c), norm(s.b - c)});
    std::vector<scenario::DoorEvent> events;
    for (const auto& e : scenario.doors) {
      if (e.index != static_cast<int>(i)) continue;
      events.push_back(e);
      if (e.close_within_m) d.close_within_m = *e.close_within_m;
    }
    d.schedule = DoorSchedule(events);
    d.closed = d.schedule.closed_at(0);
    doors_.push_back(std::move(d));
  }

  for (const auto& b : scenario.boxes) boxes_.push_back(BoxState{Rect{b.pose, b.length, b.width}, true, false});
  for (const auto& a : scenario.actors) {
    actors_.emplace_back(a, params_.actor_pause_margin_m);
    actor_states_.push_back(ActorState{actors_.back().rect(), false, false, false, -1});
  }
  for (const auto& q : scenario.people) {
    people_.emplace_back(q);
    people_states_.push_back(PersonState{people_.back().disc_at(0), true, false});
  }
  for (const auto& f : scenario.faults) {
    FaultWindow w{f.kind, to_ns(f.from_s), to_ns(f.to_s), f.magnitude, false, -1};
    if (f.kind == FaultKind::box_in_path) {
      w.object = static_cast<int>(boxes_.size());
      const double size = params_.box_in_path_size_m;
      boxes_.push_back(BoxState{Rect{{}, size, size}, false, true});
    } else if (f.kind == FaultKind::person_in_front) {
      w.object = static_cast<int>(people_states_.size());
      people_states_.push_back(PersonState{Disc{{}, params_.person_in_front_radius_m}, false, true});
    }
    faults_.push_back(w);
  }

  // Laser beam directions in the robot frame, computed once.
  const int n = params_.beams;
  const double inc = n > 1 ? (params_.angle_max - params_.angle_min) / (n - 1) : 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = params_.angle_min + i * inc;
    beam_dirs_.push_back({std::cos(a), std::sin(a)});
  }
  last_ranges_.assign(static_cast<size_t>(n), 0.0f);
  shuffle_.resize(static_cast<size_t>(n));
  size_t dyn_segments = 0;
  for (const Door& d : doors_) dyn_segments += d.sides.size();
  dyn_segments += 4 * (boxes_.size() + actors_.size());
  dyn_segments_.reserve(dyn_segments);
  dyn_objects_.reserve(doors_.size() + boxes_.size() + actors_.size());
  dyn_discs_.reserve(people_states_.size());

  // Odometry drift.
  wheel_period_ns_ = params_.wheel_factor_period_s > 0.0 ? to_ns(params_.wheel_factor_period_s) : 0;
  redraw_wheel_factors();
  next_wheel_draw_ns_ = wheel_period_ns_;

  // Start pose.
  if (scenario.random_start) {
    const map::Polygon& area = *map.start_area;
    double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
    for (const Segment& s : area.sides)
      for (const Vec2& q : {s.a, s.b}) {
        min_x = std::min(min_x, q.x), max_x = std::max(max_x, q.x);
        min_y = std::min(min_y, q.y), max_y = std::max(max_y, q.y);
      }
    bool found = false;
    for (int k = 0; k < params_.start_attempts && !found; ++k) {
      const Pose2 cand{rng_start_.uniform(min_x, max_x), rng_start_.uniform(min_y, max_y),
                       wrap_angle(rng_start_.uniform(-kPi, kPi))};
      if (!inside(area, position(cand))) continue;
      if (clearance_at(cand) < params_.start_clearance_m) continue;
      start_ = cand;
      found = true;
    }
    if (!found)
      return Error{where(scenario) + ": start: random found no pose in the start_area of " + map.source +
                   " with the footprint " + std::to_string(params_.start_clearance_m) + " m from everything (" +
                   std::to_string(params_.start_attempts) + " attempts)"};
  } else {
    start_ = scenario.start;
    start_.theta = wrap_angle(start_.theta);
    // A run that starts in contact is judged a collision at 0.000 s (exit 1) although the mistake is
    // the scenario's: refused here, where boxes, people, actors and doors at t = 0 are known.
    if (overlaps_anything(start_)) {
      std::ostringstream at;
      at << "(" << start_.x << ", " << start_.y << ", " << scenario.start.theta << ")";
      return Error{where(scenario) + ": key 'start': the robot at " + at.str() +
                   " overlaps a wall, cabinet, box, actor, person or closed door at t = 0 (the start must be on "
                   "the free floor)"};
    }
  }
  pose_ = start_;
  in_contact_ = overlaps_anything(pose_);
  contact_latch_ = in_contact_;
  contact_events_ = in_contact_ ? 1 : 0;
  return true;
}

void World::redraw_wheel_factors() noexcept {
  std::array<double, 3> f{};
  for (double& x : f) x = 1.0 + params_.wheel_factor_max * rng_wheels_.uniform(-1.0, 1.0);
  base_.set_wheel_factors(f);
}

bool World::door_closed(int door) const noexcept {
  return door >= 0 && door < static_cast<int>(doors_.size()) && doors_[static_cast<size_t>(door)].closed;
}

const std::vector<Segment>& World::door_sides(int door) const noexcept {
  static const std::vector<Segment> kNone;
  if (door < 0 || door >= static_cast<int>(doors_.size())) return kNone;
  return doors_[static_cast<size_t>(door)].sides;
}

bool World::request_open_door(const Pose2& robot) noexcept {
  bool opened = false;
  for (Door& d : doors_) {
    if (!d.closed || d.sides.empty()) continue;
    // The doorway runs along the door's longest side; measure the robot centre in that frame.
    const Segment* longest = &d.sides.front();
    for (const Segment& s : d.sides)
      if (norm(s.b - s.a) > norm(longest->b - longest->a)) longest = &s;
    const Vec2 along = (1.0 / norm(longest->b - longest->a)) * (longest->b - longest->a);
    const Vec2 across{-along.y, along.x};
    double lo_u = INFINITY, hi_u = -INFINITY, lo_v = INFINITY, hi_v = -INFINITY;
    for (const Segment& s : d.sides) {
      for (const Vec2& p : {s.a, s.b}) {
        lo_u = std::min(lo_u, dot(p, along));
        hi_u = std::max(hi_u, dot(p, along));
        lo_v = std::min(lo_v, dot(p, across));
        hi_v = std::max(hi_v, dot(p, across));
      }
    }
    const Vec2 r = position(robot);
    const double u = dot(r, along) - 0.5 * (lo_u + hi_u);
    const double v = dot(r, across) - 0.5 * (lo_v + hi_v);
    if (std::abs(u) > 0.5 * (hi_u - lo_u) || std::abs(v) > kDoorRequestReach) continue;
    d.opened_on_request = true;
    d.closed = false;
    opened = true;
  }
  return opened;
}

bool World::fault_active(FaultKind kind, int64_t t_ns, double* magnitude) const noexcept {
  for (const FaultWindow& f : faults_)
    if (f.kind == kind && t_ns >= f.from_ns && t_ns <= f.to_ns) {
      if (magnitude) *magnitude = f.magnitude;
      return true;
    }
  return false;
}

void World::advance_to(int64_t t_ns) noexcept {
  while (now_ns_ < t_ns) step(std::min(substep_ns_, t_ns - now_ns_));
}

void World::command(double vx, double vy, double w, int64_t t_ns) noexcept {
  advance_to(t_ns);
  if (!base_.command({vx, vy, w}, now_ns_)) ++non_finite_commands_;
}

void World::step(int64_t dt_ns) noexcept {
  const int64_t t0 = now_ns_;
  const double dt = dt_ns * 1e-9;
  if (wheel_period_ns_ > 0 && t0 >= next_wheel_draw_ns_) {
    redraw_wheel_factors();
    next_wheel_draw_ns_ += wheel_period_ns_;
  }

  const Twist ideal = base_.step(t0, dt);
  Twist truth = base_.distort(ideal);
  double slip = 0.0;
  if (fault_active(FaultKind::wheel_slip, t0, &slip)) {
    const double k = 1.0 - slip;
    truth = {truth.vx * k, truth.vy * k, truth.w * k};
  }

  double fraction = 1.0;
  bool stopped = false;
  Pose2 next = pose_;
  if (moving(truth)) {
    next = integrate(pose_, truth, dt);
    if (blocked(pose_, next)) {
      // Stop at contact: the largest part of this substep that adds no new overlap.
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < 16; ++k) {  // 2^-16 of a substep: well under a micrometre
        const double mid = 0.5 * (lo + hi);
        if (blocked(pose_, integrate(pose_, truth, mid * dt)))
          hi = mid;
        else
          lo = mid;
      }
      fraction = lo;
      next = integrate(pose_, truth, lo * dt);
      stopped = true;
    }
  }
  if (moving(ideal)) {
    const double used = fraction * dt;
    odom_ = integrate(odom_, ideal, used);
    odom_dist_ += std::hypot(ideal.vx, ideal.vy) * used;
    odom_turn_ += std::abs(ideal.w) * used;
  }
  pose_ = next;
  if (stopped) {
    base_.stall();
    true_twist_ = Twist{};
  } else {
    true_twist_ = truth;
  }

  now_ns_ = t0 + dt_ns;
  update_objects(now_ns_, dt);

  const bool contact = stopped || overlaps_anything(pose_);
  if (contact && !in_contact_) ++contact_events_;
  in_contact_ = contact;
  contact_latch_ = contact_latch_ || contact;
}

void World::update_objects(int64_t t_ns, double dt) noexcept {
  for (Door& d : doors_) {
    if (d.close_within_m > 0.0 && norm(d.centre - position(pose_)) <= d.close_within_m) d.shut_by_approach = true;
    d.closed = !d.opened_on_request && (d.shut_by_approach || d.schedule.closed_at(t_ns));
  }
  for (size_t i = 0; i < actors_.size(); ++i) {
    actors_[i].step(position(pose_), t_ns, dt);
    actor_states_[i] = ActorState{actors_[i].rect(), actors_[i].triggered(), actors_[i].paused(), actors_[i].finished(),
                                  actors_[i].trigger_time_ns()};
  }
  for (size_t i = 0; i < people_.size(); ++i) people_states_[i].disc = people_[i].disc_at(t_ns);
  fire_faults(t_ns);
}

void World::fire_faults(int64_t t_ns) noexcept {
  for (FaultWindow& f : faults_) {
    const bool is_box = f.kind == FaultKind::box_in_path;
    const bool is_person = f.kind == FaultKind::person_in_front;
    if (f.kind == FaultKind::odom_jump && !f.fired && t_ns >= f.from_ns) {
      odom_ = integrate(odom_, {f.magnitude, 0.0, 0.0}, 1.0);  // jump along the odometry heading
      f.fired = true;
    }
    if (f.kind == FaultKind::kidnap && !f.fired && t_ns >= f.from_ns) {
      kidnap(f.magnitude > 0.0 ? f.magnitude : 2.0);
      f.fired = true;
    }
    if (!is_box && !is_person) continue;
    if (!f.fired && t_ns >= f.from_ns) {
      // In the direction of travel (heading when nearly still), beyond the footprint's edge.
      const Vec2 v = rotate({true_twist_.vx, true_twist_.vy}, pose_.theta);
      const double speed = norm(v);
      const Vec2 dir = speed > 0.05 ? (1.0 / speed) * v : Vec2{std::cos(pose_.theta), std::sin(pose_.theta)};
      const Vec2 local = rotate(dir, -pose_.theta);
      const double edge = (local.x > 0 ? kFootprint.max_x : kFootprint.min_x) * local.x +
                          (local.y > 0 ? kFootprint.max_y : kFootprint.min_y) * local.y;
      if (is_box) {
        BoxState& b = boxes_[static_cast<size_t>(f.object)];
        const double gap = f.magnitude > 0.0 ? f.magnitude : params_.box_in_path_gap_m;
        const Vec2 c = position(pose_) + (edge + gap + 0.5 * b.rect.length) * dir;
        b.rect.pose = {c.x, c.y, std::atan2(dir.y, dir.x)};
        b.present = true;
      } else {
        PersonState& q = people_states_[static_cast<size_t>(f.object)];
        const double gap = f.magnitude > 0.0 ? f.magnitude : params_.person_in_front_gap_m;
        q.disc.centre = position(pose_) + (edge + gap + q.disc.radius) * dir;
        q.present = true;
      }
      f.fired = true;
    }
    if (f.fired && f.to_ns > f.from_ns && t_ns > f.to_ns) {
      if (is_box)
        boxes_[static_cast<size_t>(f.object)].present = false;
      else
        people_states_[static_cast<size_t>(f.object)].present = false;
    }
  }
}

void World::kidnap(double distance) noexcept {
  // The first of 16 directions (starting along the heading) whose pose at `distance` is inside the
  // building and clear of everything by 0.2 m.
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (const Segment& s : grid_.segments()) {
    min_x = std::min({min_x, s.a.x, s.b.x});
    max_x = std::max({max_x, s.a.x, s.b.x});
    min_y = std::min({min_y, s.a.y, s.b.y});
    max_y = std::max({max_y, s.a.y, s.b.y});
  }
  for (int k = 0; k < 16; ++k) {
    const double a = pose_.theta + k * (2.0 * kPi / 16.0);
    const Pose2 p{pose_.x + distance * std::cos(a), pose_.y + distance * std::sin(a), pose_.theta};
    if (p.x < min_x || p.x > max_x || p.y < min_y || p.y > max_y) continue;
    if (nearest_at(p).distance < 0.2) continue;
    pose_ = p;
    return;
  }
}

bool World::blocked(const Pose2& from, const Pose2& to) const noexcept {
  // A move is refused when it makes the footprint overlap something it did not overlap before, so
  // a robot that something else moved into can still back out.
  const LocalBox& fp = kFootprint;
  const double r = bounding_radius(fp);
  bool hit = false;
  const Vec2 lo{std::min(from.x, to.x) - r, std::min(from.y, to.y) - r};
  const Vec2 hi{std::max(from.x, to.x) + r, std::max(from.y, to.y) + r};
  const PlacedBox pf(from, fp), pt(to, fp);
  const auto& segs = grid_.segments();
  grid_.for_each_near(lo, hi, [&](int i) {
    if (!hit && box_overlaps_segment(pt, segs[static_cast<size_t>(i)]) &&
        !box_overlaps_segment(pf, segs[static_cast<size_t>(i)]))
      hit = true;
  });
  if (hit) return true;
  for (const Door& d : doors_) {
    if (!d.closed || norm(d.centre - position(to)) > d.radius + r) continue;
    for (const Segment& s : d.sides)
      if (box_overlaps_segment(pt, s) && !box_overlaps_segment(pf, s)) return true;
  }
  for (const BoxState& b : boxes_)
    if (b.present && box_overlaps_rect(to, fp, b.rect) && !box_overlaps_rect(from, fp, b.rect)) return true;
  for (const ActorState& a : actor_states_)
    if (box_overlaps_rect(to, fp, a.rect) && !box_overlaps_rect(from, fp, a.rect)) return true;
  for (const PersonState& q : people_states_)
    if (q.present && box_overlaps_disc(pt, q.disc) && !box_overlaps_disc(pf, q.disc)) return true;
  return false;
}

bool World::overlaps_anything(const Pose2& pose) const noexcept {
  const LocalBox& fp = kFootprint;
  const double r = bounding_radius(fp);
  bool hit = false;
  const PlacedBox placed(pose, fp);
  const auto& segs = grid_.segments();
  grid_.for_each_near({pose.x - r, pose.y - r}, {pose.x + r, pose.y + r}, [&](int i) {
    if (!hit && box_overlaps_segment(placed, segs[static_cast<size_t>(i)])) hit = true;
  });
  if (hit) return true;
  for (const Door& d : doors_) {
    if (!d.closed || norm(d.centre - position(pose)) > d.radius + r) continue;
    for (const Segment& s : d.sides)
      if (box_overlaps_segment(placed, s)) return true;
  }
  for (const BoxState& b : boxes_)
    if (b.present && box_overlaps_rect(pose, fp, b.rect)) return true;
  for (const ActorState& a : actor_states_)
    if (box_overlaps_rect(pose, fp, a.rect)) return true;
  for (const PersonState& q : people_states_)
    if (q.present && box_overlaps_disc(placed, q.disc)) return true;
  return false;
}

Nearest World::nearest_at(const Pose2& pose) const noexcept {
  const LocalBox& fp = kFootprint;
  const double r = bounding_radius(fp);
  const Vec2 c = position(pose);
  const PlacedBox placed(pose, fp);
  Nearest best;
  const auto consider = [&](double d, ObstacleKind kind, int index) {
    if (d < best.distance) best = Nearest{d, kind, index};
  };
  const auto& segs = grid_.segments();
  for (size_t i = 0; i < segs.size(); ++i) {
    // The centre's distance minus the footprint radius bounds the footprint's distance from below.
    if (distance(c, segs[i]) - r >= best.distance) continue;
    consider(box_segment_distance(placed, segs[i]), ObstacleKind::wall, static_cast<int>(i));
  }
  for (size_t i = 0; i < doors_.size(); ++i) {
    if (!doors_[i].closed || norm(doors_[i].centre - c) - doors_[i].radius - r >= best.distance) continue;
    for (const Segment& s : doors_[i].sides)
      consider(box_segment_distance(placed, s), ObstacleKind::door, static_cast<int>(i));
  }
  for (size_t i = 0; i < boxes_.size(); ++i)
    if (boxes_[i].present)
      consider(box_rect_distance(pose, fp, boxes_[i].rect), ObstacleKind::box, static_cast<int>(i));
  for (size_t i = 0; i < actor_states_.size(); ++i)
    consider(box_rect_distance(pose, fp, actor_states_[i].rect), ObstacleKind::actor, static_cast<int>(i));
  for (size_t i = 0; i < people_states_.size(); ++i)
    if (people_states_[i].present)
      consider(box_disc_distance(pose, fp, people_states_[i].disc), ObstacleKind::person, static_cast<int>(i));
  return best;
}

bool World::consume_contact() noexcept {
  const bool c = contact_latch_;
  contact_latch_ = in_contact_;  // a contact that persists is seen again by the next call
  return c;
}

void World::cast_scan(float* ranges) noexcept {
  // Everything that moves or opens, gathered once per sweep with a bounding circle per object.
  dyn_segments_.clear();
  dyn_objects_.clear();
  dyn_discs_.clear();
  const auto add_object = [&](Vec2 centre, double radius) {
    dyn_objects_.push_back(DynObject{centre, radius, static_cast<uint32_t>(dyn_segments_.size()), 0});
  };
  for (const Door& d : doors_) {
    if (!d.closed) continue;
    add_object(d.centre, d.radius);
    for (const Segment& s : d.sides) dyn_segments_.push_back(s);
  }
  const auto add_rect = [&](const Rect& rect) {
    add_object(position(rect.pose), 0.5 * std::hypot(rect.length, rect.width));
    for (const Segment& s : sides(rect)) dyn_segments_.push_back(s);
  };
  for (const BoxState& b : boxes_)
    if (b.present) add_rect(b.rect);
  for (const ActorState& a : actor_states_) add_rect(a.rect);
  for (size_t k = 0; k < dyn_objects_.size(); ++k) {
    const uint32_t end =
        k + 1 < dyn_objects_.size() ? dyn_objects_[k + 1].first : static_cast<uint32_t>(dyn_segments_.size());
    dyn_objects_[k].count = end - dyn_objects_[k].first;
  }
  for (const PersonState& q : people_states_)
    if (q.present) dyn_discs_.push_back(q.disc);

  const Vec2 o = position(pose_);
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  const double range_max = params_.range_max;
  const double sigma = params_.range_noise_sigma;
  float no_return = 0.0f;
  switch (params_.no_return) {
    case NoReturn::zero:
      no_return = 0.0f;
      break;
    case NoReturn::infinity:
      no_return = INFINITY;
      break;
    case NoReturn::beyond_max:
      no_return = static_cast<float>(range_max + 1.0);
      break;
  }
  const size_t n = beam_dirs_.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 u = beam_dirs_[i];
    const Vec2 d{c * u.x - s * u.y, s * u.x + c * u.y};
    double best = grid_.cast(o, d, range_max);
    for (const DynObject& obj : dyn_objects_) {
      if (ray_disc(o, d, obj.centre, obj.radius) >= best) continue;
      for (uint32_t k = obj.first; k < obj.first + obj.count; ++k)
        best = std::min(best, ray_segment(o, d, dyn_segments_[k]));
    }
    for (const Disc& q : dyn_discs_) best = std::min(best, ray_disc(o, d, q.centre, q.radius));
    const double noise = sigma > 0.0 ? sigma * rng_laser_.normal() : 0.0;
    ranges[i] = best <= range_max ? static_cast<float>(std::max(0.0, best + noise)) : no_return;  // never negative
  }
}

bool World::scan(int64_t t_ns, msgs::LaserScan& out) noexcept {
  advance_to(t_ns);
  if (fault_active(FaultKind::laser_dropout, now_ns_)) return false;
  const int n = params_.beams;
  out.header.stamp_ns = now_ns_;
  out.header.seq = ++scan_seq_;
  out.angle_min = params_.angle_min;
  out.angle_increment = n > 1 ? (params_.angle_max - params_.angle_min) / (n - 1) : 0.0;
  out.range_min = static_cast<float>(params_.range_min);
  out.range_max = static_cast<float>(params_.range_max);
  out.count = static_cast<uint32_t>(n);
  if (fault_active(FaultKind::frozen_scan, now_ns_) && has_last_scan_) {
    std::copy(last_ranges_.begin(), last_ranges_.end(), out.ranges);
    return true;
  }
  cast_scan(out.ranges);
  double fraction = 0.0;
  if (fault_active(FaultKind::bad_ranges, now_ns_, &fraction)) {
    // Exactly round(fraction * n) distinct beams (all when fraction <= 0 or >= 1), cycling through
    // NaN, +inf and 0.
    const int bad = (fraction <= 0.0 || fraction >= 1.0) ? n : static_cast<int>(std::lround(fraction * n));
    for (int i = 0; i < n; ++i) shuffle_[static_cast<size_t>(i)] = i;
    for (int k = 0; k < bad; ++k) {
      const int j = k + static_cast<int>(rng_faults_.uniform01() * (n - k));
      std::swap(shuffle_[static_cast<size_t>(k)], shuffle_[static_cast<size_t>(j)]);
      const float v = k % 3 == 0 ? NAN : (k % 3 == 1 ? INFINITY : 0.0f);
      out.ranges[shuffle_[static_cast<size_t>(k)]] = v;
    }
  }
  std::copy(out.ranges, out.ranges + n, last_ranges_.begin());
  has_last_scan_ = true;
  return true;
}

void World::odometry(int64_t t_ns, msgs::Odometry& out) noexcept {
  advance_to(t_ns);
  if (params_.odom_noise_xy > 0.0 && odom_dist_ > 0.0) {
    const double k = params_.odom_noise_xy * std::sqrt(odom_dist_);
    odom_.x += k * rng_odom_.normal();
    odom_.y += k * rng_odom_.normal();
  }
  if (params_.odom_noise_theta > 0.0 && odom_turn_ > 0.0)
    odom_.theta = wrap_angle(odom_.theta + params_.odom_noise_theta * std::sqrt(odom_turn_) * rng_odom_.normal());
  odom_dist_ = 0.0;
  odom_turn_ = 0.0;
  out.header.stamp_ns = now_ns_;
  out.header.seq = ++odom_seq_;
  out.x = odom_.x;
  out.y = odom_.y;
  out.theta = odom_.theta;
  const Twist v = base_.ideal();
  out.vx = v.vx;
  out.vy = v.vy;
  out.w = v.w;
}

void World::ground_truth(msgs::GroundTruth& out) noexcept {
  out.header.stamp_ns = now_ns_;
  out.header.seq = ++truth_seq_;
  out.x = pose_.x;
  out.y = pose_.y;
  out.theta = pose_.theta;
  out.vx = true_twist_.vx;
  out.vy = true_twist_.vy;
  out.w = true_twist_.w;
}

}  // namespace pp::sim
