// Remembered openings: matching, blending and the choice of the next one (see opening_memory.hpp).
#include "mission/opening_memory.hpp"

#include <algorithm>
#include <cmath>

namespace pp::mission {

namespace {

// The same opening seen again: the middle within 0.4 m, the direction within 0.5 rad, the width
// within 0.3 m.
bool matches(const Opening& x, const Opening& y) noexcept {
  return norm(x.mid - y.mid) < 0.4 && dot(x.direction, y.direction) > std::cos(0.5) &&
         std::fabs(x.width - y.width) < 0.3;
}

void blend(Opening& x, const Opening& y, double alpha) noexcept {
  x.a = (1.0 - alpha) * x.a + alpha * y.a;
  x.b = (1.0 - alpha) * x.b + alpha * y.b;
  x.mid = 0.5 * (x.a + x.b);
  const Vec2 ab = x.a - x.b;
  x.width = norm(ab);
  if (x.width > 1e-6) {
    const Vec2 u = (1.0 / x.width) * ab;  // b -> a points left of the direction of travel
    Vec2 dir{u.y, -u.x};
    if (dot(dir, x.direction) < 0.0) dir = -1.0 * dir;
    x.direction = dir;
  }
  x.reach = std::max(x.reach, y.reach);
  ++x.sightings;
}

}  // namespace

const char* to_string(OpeningState s) noexcept {
  switch (s) {
    case OpeningState::candidate:
      return "candidate";
    case OpeningState::dead_end:
      return "dead end";
    case OpeningState::exit:
      return "exit";
  }
  return "?";
}

int OpeningMemory::observe(const Gap& g, const Pose2& odom) noexcept {
  Opening m;
  m.a = transform(odom, g.a);
  m.b = transform(odom, g.b);
  m.mid = transform(odom, g.mid);
  m.direction = rotate(g.direction, odom.theta);
  m.width = g.width;
  m.reach = g.reach;
  m.sightings = 1;
  for (int i = 0; i < count_; ++i) {
    // A dead end seen again from elsewhere may show its back corner as an edge: near is enough.
    const bool same =
        items_[i].state == OpeningState::dead_end ? norm(items_[i].mid - m.mid) < 0.6 : matches(items_[i], m);
    if (!same) continue;
    // A judged opening keeps its place: a dead end stays where it was judged.
    if (items_[i].state == OpeningState::candidate) {
      blend(items_[i], m, items_[i].sightings == 1 ? 0.5 : 0.3);
    } else {
      ++items_[i].sightings;
    }
    return i;
  }
  int slot = count_;
  if (count_ == kCapacity) {
    // Full: the least seen candidate goes (judged openings are never forgotten).
    slot = -1;
    for (int i = 0; i < count_; ++i)
      if (items_[i].state == OpeningState::candidate && (slot < 0 || items_[i].sightings < items_[slot].sightings))
        slot = i;
    if (slot < 0) return -1;
  } else {
    ++count_;
  }
  items_[slot] = m;
  return slot;
}

bool OpeningMemory::confirmed_deep(int i) const noexcept {
  const Opening& o = items_[i];
  return o.state != OpeningState::dead_end && o.sightings >= p_.confirm_detections && o.reach >= p_.exit_depth;
}

int OpeningMemory::next(Vec2 from) const noexcept {
  int best = -1;
  double best_cost = 0.0;
  for (int i = 0; i < count_; ++i) {
    const Opening& o = items_[i];
    if (o.state == OpeningState::dead_end || o.sightings < p_.confirm_detections) continue;
    // Deep ones first (10 m ahead of any candidate), then near ones; each failed approach counts 5 m.
    const double cost = norm(o.mid - from) + 5.0 * o.failures - (confirmed_deep(i) ? 10.0 : 0.0);
    if (best < 0 || cost < best_cost) {
      best = i;
      best_cost = cost;
    }
  }
  return best;
}

}  // namespace pp::mission
