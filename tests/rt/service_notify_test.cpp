// What systemd is told: READY only once every task has run, WATCHDOG only while every task keeps
// cycling (a stalled task stops the pings), and the messages on a real NOTIFY_SOCKET.
#include "rt/service_notify.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "../support/fake_systemd.hpp"

namespace pp::rt {
namespace {

class Idle final : public Task {
 public:
  Idle(const char* name, Nanos period) : Task(TaskSpec{name, period, period, 1}) {}
  void step(Nanos) noexcept override {}
  void ran_at(Nanos t) {
    stats().last_start.store(t);
    stats().cycles.fetch_add(1);
  }
};

}  // namespace

TEST_CASE("liveness: started only after every task ran once") {
  Idle a("a", from_millis(10)), b("b", from_millis(200));
  const TaskLiveness live({&a, &b}, from_millis(250));
  CHECK_FALSE(live.all_started());
  a.ran_at(0);
  CHECK_FALSE(live.all_started());
  b.ran_at(0);
  CHECK(live.all_started());
}

TEST_CASE("liveness: a task counts as alive for the grace plus two of its periods, not longer") {
  Idle fast("fast", from_millis(10)), slow("slow", from_millis(200));
  const TaskLiveness live({&fast, &slow}, from_millis(250));
  fast.ran_at(from_millis(1000));
  slow.ran_at(from_millis(1000));
  std::string late;
  CHECK(live.all_alive(from_millis(1270), &late));  // fast: 250 + 20 ms
  CHECK_FALSE(live.all_alive(from_millis(1271), &late));
  CHECK(late == "fast");
  fast.ran_at(from_millis(1640));
  CHECK(live.all_alive(from_millis(1650)));  // slow: 250 + 400 ms
  CHECK_FALSE(live.all_alive(from_millis(1651), &late));
  CHECK(late == "slow");
}

TEST_CASE("service notify: READY=1, WATCHDOG=1 only while alive, STATUS, STOPPING=1 on the socket") {
  test::FakeSystemd systemd("rt");
  REQUIRE(systemd.bound());
  ::setenv("NOTIFY_SOCKET", systemd.path().c_str(), 1);
  CHECK(service_notify_enabled());
  Idle task("control", from_millis(20));
  const TaskLiveness live({&task}, from_millis(250));
  notify_ready();
  CHECK(systemd.receive() == "READY=1");
  task.ran_at(from_millis(100));
  CHECK(notify_watchdog_if_alive(live, from_millis(200)));
  CHECK(systemd.receive() == "WATCHDOG=1");
  CHECK_FALSE(notify_watchdog_if_alive(live, from_millis(500)));  // stalled: no ping
  CHECK(systemd.receive().empty());
  notify_status("hospital: cabinet 3");
  CHECK(systemd.receive() == "STATUS=hospital: cabinet 3");
  notify_stopping();
  CHECK(systemd.receive() == "STOPPING=1");
  ::unsetenv("NOTIFY_SOCKET");
}

TEST_CASE("service notify: without NOTIFY_SOCKET nothing is sent and nothing fails") {
  ::unsetenv("NOTIFY_SOCKET");
  CHECK_FALSE(service_notify_enabled());
  notify_ready();
  notify_stopping();
}

}  // namespace pp::rt
