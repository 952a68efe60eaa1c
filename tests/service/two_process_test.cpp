// The two-process setup as the systemd units run it (config/systemd): iox-roudi, `picopilot
// safety` and `picopilot controller` as separate processes. The controller is killed (SIGKILL)
// mid-drive: the safety process must begin the stop within 100 ms, brake without ever speeding
// up again, and bring the base to rest; a new controller then runs the mission to success.
// Times are the messages' own CLOCK_MONOTONIC stamps, compared with the moment of the kill. Both
// processes are given a NOTIFY_SOCKET, as Type=notify units are: READY=1 and WATCHDOG=1 must come,
// and the safety process must go on pinging its watchdog after the controller died.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "../support/child_process.hpp"
#include "../support/fake_systemd.hpp"
#include "../support/roudi_wait.hpp"
#include "msgs/topics.hpp"
#include "rt/bus.hpp"
#include "safety/safety_params.hpp"

namespace pp {
namespace {

using msgs::SafetyReason;
using test::ChildProcess;

constexpr const char* kScenario = PICOPILOT_SOURCE_DIR "/maps/scenarios/hospital_demo.yaml";
constexpr double kDriving = 0.3;   // m/s of true speed at which the controller is killed
constexpr int kStartsAllowed = 3;  // controller starts after the kill (systemd would go on)

double speed(double vx, double vy) { return std::hypot(vx, vy); }

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

struct Stop {
  double detect_s = -1;   // kill -> first status with command_stale or heartbeat_missed active
  double zero_s = -1;     // kill -> first zero command
  double rest_s = -1;     // kill -> true speed below 1 cm/s
  bool monotonic = true;  // the command never grew again after detection
  double speed_at_kill = 0;
};

}  // namespace

TEST_CASE("two processes: a killed controller stops the base within 100 ms and a new one completes the mission") {
  REQUIRE_FALSE(rt::lock_holder(rt::roudi_lock_path()).has_value());
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/picopilot_two_process_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string report_path = dir + "/report.json";

  ChildProcess roudi({"/usr/bin/iox-roudi", "-c", PICOPILOT_SOURCE_DIR "/config/roudi.toml"}, dir + "/roudi.log");
  REQUIRE(roudi.started());
  REQUIRE(test::wait_for_roudi(5.0));

  test::FakeSystemd safety_systemd("safety"), controller_systemd("controller");
  REQUIRE(safety_systemd.bound());
  REQUIRE(controller_systemd.bound());
  ChildProcess safety({PICOPILOT_EXE, "safety", kScenario, "--quiet", "--report", report_path}, dir + "/safety.log",
                      {"NOTIFY_SOCKET=" + safety_systemd.path()});
  REQUIRE(safety.started());
  Stop stop;
  {
    auto bus = rt::Bus::start(rt::BusMode::external, "picopilot-test");
    REQUIRE(bus);
    rt::Subscriber<msgs::SafetyStatus> status(**bus, topics::kSafetyStatus, rt::QueueKind::queued, 512);
    rt::Subscriber<msgs::GroundTruth> truth(**bus, topics::kGroundTruth, rt::QueueKind::queued, 512);
    rt::Subscriber<msgs::MissionEvent> events(**bus, topics::kMissionEvent, rt::QueueKind::queued, 64);

    auto controller = std::make_unique<ChildProcess>(
        std::vector<std::string>{PICOPILOT_EXE, "controller", kScenario, "--quiet"}, dir + "/controller.log",
        std::vector<std::string>{"NOTIFY_SOCKET=" + controller_systemd.path()});
    REQUIRE(controller->started());

    // What the processes tell "systemd", read as it arrives (a datagram queue holds only a few).
    std::vector<std::string> safety_notes, controller_notes;
    const auto read_notifications = [&] {
      for (const std::string& m : safety_systemd.receive_all()) safety_notes.push_back(m);
      for (const std::string& m : controller_systemd.receive_all()) controller_notes.push_back(m);
    };

    // Until the robot drives at kDriving, before it reaches its first cabinet.
    bool announced = false, driving = false;
    for (int i = 0; i < 6000 && !driving; ++i) {  // at most 60 s
      sleep_ms(10);
      read_notifications();
      events.drain([&](const msgs::MissionEvent& e) {
        if (e.kind == msgs::MissionEventKind::announcement) announced = true;
      });
      truth.drain([&](const msgs::GroundTruth& g) {
        if (speed(g.vx, g.vy) >= kDriving) {
          driving = true;
          stop.speed_at_kill = speed(g.vx, g.vy);
        }
      });
      status.drain([](const msgs::SafetyStatus&) {});
      REQUIRE_FALSE(safety.wait(0).has_value());
    }
    INFO("controller log:\n" << controller->log_tail());
    REQUIRE(driving);
    REQUIRE_FALSE(announced);
    const auto pings = [](const std::vector<std::string>& m) {
      return std::count(m.begin(), m.end(), std::string("WATCHDOG=1"));
    };
    REQUIRE_FALSE(safety_notes.empty());
    REQUIRE_FALSE(controller_notes.empty());
    CHECK(safety_notes.front() == "READY=1");
    CHECK(controller_notes.front() == "READY=1");
    CHECK(pings(safety_notes) > 10);  // every 50 ms while driving
    CHECK(pings(controller_notes) > 10);
    const std::size_t safety_pings_before_kill = pings(safety_notes);

    const rt::Nanos kill_time = rt::monotonic_now();
    controller->signal(SIGKILL);
    REQUIRE(controller->wait(5.0) == std::optional<int>(-SIGKILL));

    const uint32_t watchdog =
        safety::reason_bit(SafetyReason::command_stale) | safety::reason_bit(SafetyReason::heartbeat_missed);
    double last_command = 1e9;
    for (int i = 0; i < 300; ++i) {  // 1.5 s
      sleep_ms(5);
      read_notifications();
      status.drain([&](const msgs::SafetyStatus& s) {
        if (s.header.stamp_ns <= kill_time) return;
        const double t = rt::to_seconds(s.header.stamp_ns - kill_time);
        if (stop.detect_s < 0 && (s.active_faults & watchdog) != 0) stop.detect_s = t;
        if (stop.detect_s < 0) return;
        const double v = speed(s.vx, s.vy);
        if (v > last_command + 1e-9) stop.monotonic = false;
        last_command = v;
        if (stop.zero_s < 0 && v == 0.0 && s.w == 0.0) stop.zero_s = t;
      });
      truth.drain([&](const msgs::GroundTruth& g) {
        if (g.header.stamp_ns <= kill_time || stop.rest_s >= 0) return;
        if (speed(g.vx, g.vy) < 0.01 && std::fabs(g.w) < 0.01)
          stop.rest_s = rt::to_seconds(g.header.stamp_ns - kill_time);
      });
    }
    std::printf(
        "controller killed at %.2f m/s: stop begun after %.0f ms, zero command after %.0f ms, "
        "base at rest after %.0f ms\n",
        stop.speed_at_kill, stop.detect_s * 1e3, stop.zero_s * 1e3, stop.rest_s * 1e3);
    std::fflush(stdout);
    CHECK(stop.detect_s >= 0);
    CHECK(stop.detect_s <= 0.1);
    CHECK(stop.monotonic);
    CHECK(stop.zero_s >= 0);
    CHECK(stop.rest_s >= 0);
    // The safety process's own threads are fine: it keeps telling systemd so (1.5 s: 30 pings).
    CHECK(pings(safety_notes) - safety_pings_before_kill >= 20);

    // systemd restarts it (Restart=on-abnormal, RestartSec=1s), and so does this test: a start
    // that iceoryx aborts while RouDi is still dropping the killed controller is started again,
    // as the unit would. The new controller localizes again, away from the start area, and runs
    // the mission from its first cabinet.
    int starts = 0;
    const auto start_controller = [&] {
      ++starts;
      controller =
          std::make_unique<ChildProcess>(std::vector<std::string>{PICOPILOT_EXE, "controller", kScenario, "--quiet"},
                                         dir + "/controller" + std::to_string(starts + 1) + ".log");
      return controller->started();
    };
    REQUIRE(start_controller());
    std::optional<int> safety_exit;
    for (int i = 0; i < 3000 && !safety_exit; ++i) {  // at most 300 s
      status.drain([](const msgs::SafetyStatus&) {});
      truth.drain([](const msgs::GroundTruth&) {});
      events.drain([](const msgs::MissionEvent&) {});
      read_notifications();
      safety_exit = safety.wait(0.1);
      if (!safety_exit && starts < kStartsAllowed && controller->wait(0).value_or(0) < 0) {
        std::printf("controller start %d ended abnormally:\n%s\n", starts, controller->log_tail(5).c_str());
        sleep_ms(1000);
        REQUIRE(start_controller());
      }
    }
    std::printf("controller started %d time(s) after the kill\n", starts);
    INFO("safety log:\n" << safety.log_tail() << "\ncontroller log:\n" << controller->log_tail());
    CHECK(controller->wait(10.0) == std::optional<int>(0));
    REQUIRE(safety_exit == std::optional<int>(0));
  }
  std::ifstream in(report_path);
  REQUIRE(in);
  const nlohmann::json report = nlohmann::json::parse(in);
  std::printf("after the restart: success %d, collisions %d, min clearance %.3f m, done at %.1f s\n",
              report["success"].get<bool>(), report["collisions"].get<int>(), report["min_clearance_m"].get<double>(),
              report["mission_done_t"].get<double>());
  CHECK(report["success"].get<bool>());
  CHECK(report["collisions"].get<int>() == 0);
  CHECK(report["min_clearance_m"].get<double>() >= 0.05);
  // RouDi is not asked to stop: it would SIGTERM every process registered with it, this test
  // included (iceoryx keeps a process registered until it exits). ~ChildProcess kills it; the
  // next RouDi purges the shared memory it leaves.
}

}  // namespace pp
