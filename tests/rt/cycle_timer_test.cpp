// CycleTimer: release grid, wake-up latency, deadline misses, skipping instead of bursting.
#include "rt/cycle_timer.hpp"

#include <catch2/catch.hpp>

using namespace pp::rt;

TEST_CASE("cycle timer: on time, late start, overrun with skips, event cycles", "[cycle_timer]") {
  CycleTimer timer(10, 5);  // period 10, deadline 5 (any unit)
  timer.start(0);
  CHECK(timer.next_release() == 0);
  CHECK_FALSE(timer.due(-1));

  // On time.
  Cycle c = timer.begin(0);
  CHECK(c.kind == CycleKind::timer);
  CHECK(c.release == 0);
  CycleOutcome o = timer.end(c, 3);
  CHECK_FALSE(o.deadline_missed);
  CHECK(o.skipped == 0);
  CHECK(o.wakeup_latency == 0);
  CHECK(timer.next_release() == 10);

  // Woke 2 late, ends after the deadline (15).
  c = timer.begin(12);
  CHECK(c.release == 10);
  o = timer.end(c, 16);
  CHECK(o.wakeup_latency == 2);
  CHECK(o.deadline_missed);
  CHECK(o.skipped == 0);
  CHECK(timer.next_release() == 20);

  // Ends exactly at the deadline: not a miss.
  o = timer.end(timer.begin(20), 25);
  CHECK_FALSE(o.deadline_missed);
  CHECK(timer.next_release() == 30);

  // Overrun to 55: releases 40 and 50 are skipped, next is 60 (no burst).
  o = timer.end(timer.begin(30), 55);
  CHECK(o.deadline_missed);
  CHECK(o.skipped == 2);
  CHECK(timer.next_release() == 60);

  // Ends exactly on the next release: it is not skipped.
  o = timer.end(timer.begin(60), 70);
  CHECK(o.skipped == 0);
  CHECK(timer.next_release() == 70);

  o = timer.end(timer.begin(70), 71);
  CHECK(timer.next_release() == 80);

  // An event between releases: deadline from its start, grid unchanged.
  c = timer.begin(73);
  CHECK(c.kind == CycleKind::event);
  CHECK(c.release == 73);
  o = timer.end(c, 79);
  CHECK(o.deadline_missed);  // 79 > 73 + 5
  CHECK(o.wakeup_latency == 0);
  CHECK(o.skipped == 0);
  CHECK(timer.next_release() == 80);
  CHECK_FALSE(timer.due(79));
  CHECK(timer.due(80));

  // A very late wake-up (stalled 4 periods): one cycle, then the grid moves past the stall.
  c = timer.begin(121);
  CHECK(c.kind == CycleKind::timer);
  o = timer.end(c, 122);
  CHECK(o.wakeup_latency == 41);
  CHECK(o.deadline_missed);
  CHECK(o.skipped == 4);  // 90, 100, 110, 120
  CHECK(timer.next_release() == 130);
}

TEST_CASE("cycle timer: a fallback period restarts after every event", "[cycle]") {
  CycleTimer timer(10, 5, true);  // input-driven: the period is the longest wait for input
  timer.start(0);
  CycleOutcome o = timer.end(timer.begin(0), 1);
  CHECK(timer.next_release() == 10);

  // Input at 7: an event cycle, and the fallback moves to one period after it.
  Cycle c = timer.begin(7);
  CHECK(c.kind == CycleKind::event);
  o = timer.end(c, 8);
  CHECK_FALSE(o.deadline_missed);
  CHECK(timer.next_release() == 17);
  CHECK_FALSE(timer.due(16));

  // Input keeps coming faster than the period: the timer never runs.
  timer.end(timer.begin(15), 15);
  CHECK(timer.next_release() == 25);

  // The input stops: the fallback runs a period after the last one, then on its grid.
  c = timer.begin(25);
  CHECK(c.kind == CycleKind::timer);
  o = timer.end(c, 26);
  CHECK(o.wakeup_latency == 0);
  CHECK(timer.next_release() == 35);
}
