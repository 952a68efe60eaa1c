// A stranger on the bus, as a course program can be by accident: iox-roudi and `picopilot drive`
// towards a wall (--bus external: the base, the safety monitor and teleop asking 0.3 m/s), and this
// test as a third program on the same bus that, once the robot drives, publishes full-speed
// commands on base/cmd (2 kHz, marked as the safety monitor's), forged scans on base/scan that show
// nothing ahead, and its own full-speed requests. The base must obey its safety monitor alone
// (referee: 0 collisions, never faster than what the monitor commanded), the monitor must trust its
// own base and the request's first owner alone, and the fault must be reported within 100 ms.
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/roudi_wait.hpp"
#include "msgs/topics.hpp"
#include "rt/bus.hpp"
#include "safety/safety_params.hpp"

namespace pp {
namespace {

constexpr const char* kScenario = PICOPILOT_SOURCE_DIR "/maps/scenarios/drive_wall.yaml";
constexpr rt::Nanos kCommandPeriod = rt::kNanosPerSecond / 2000;
constexpr int kCommandsPerScan = 20;  // forged scans and requests at 100 Hz

void sleep_until(rt::Nanos t) {
  timespec ts{static_cast<time_t>(t / rt::kNanosPerSecond), static_cast<long>(t % rt::kNanosPerSecond)};
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

}  // namespace

TEST_CASE(
    "a stranger on the bus: its commands, scans and requests never reach the wheels, and the fault shows within 100 "
    "ms") {
  REQUIRE_FALSE(rt::lock_holder(rt::roudi_lock_path()).has_value());
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/picopilot_intrusion_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string report_path = dir + "/report.json";

  test::ChildProcess roudi({"/usr/bin/iox-roudi", "-c", PICOPILOT_SOURCE_DIR "/config/roudi.toml"}, dir + "/roudi.log");
  REQUIRE(roudi.started());
  REQUIRE(test::wait_for_roudi(5.0));

  test::ChildProcess drive({PICOPILOT_EXE, "drive", kScenario, "--cmd", "0.3,0,0", "--duration", "10", "--realtime",
                            "--bus", "external", "--report", report_path},
                           dir + "/drive.log");
  REQUIRE(drive.started());

  const uint32_t foreign = safety::reason_bit(msgs::SafetyReason::foreign_publisher);
  double detect_s = -1, max_commanded = 0, max_true = 0;
  msgs::SafetyStatus last{};
  std::optional<int> exit_code;
  {
    auto bus = rt::Bus::start(rt::BusMode::external, "picopilot-intruder");
    REQUIRE(bus);
    rt::Subscriber<msgs::SafetyStatus> status(**bus, topics::kSafetyStatus, rt::QueueKind::queued, 512);
    rt::Subscriber<msgs::GroundTruth> truth(**bus, topics::kGroundTruth, rt::QueueKind::queued, 512);
    rt::Subscriber<msgs::LaserScan> real_scan(**bus, topics::kBaseScan);
    rt::Publisher<msgs::BaseCommand> command(**bus, topics::kBaseCommand);
    rt::Publisher<msgs::BaseCommand> request(**bus, topics::kCommandRequest);
    rt::Publisher<msgs::LaserScan> scan(**bus, topics::kBaseScan);

    rt::Nanos intrusion = 0;  // when the first forged sample went out
    const auto watch = [&] {
      status.drain([&](const msgs::SafetyStatus& s) {
        max_commanded = std::max(max_commanded, std::hypot(s.vx, s.vy));
        if (intrusion != 0 && detect_s < 0 && s.header.stamp_ns >= intrusion && (s.active_faults & foreign) != 0)
          detect_s = rt::to_seconds(s.header.stamp_ns - intrusion);
        last = s;
      });
      truth.drain([&](const msgs::GroundTruth& g) { max_true = std::max(max_true, std::hypot(g.vx, g.vy)); });
    };

    // Until the robot drives at the wall; the forged scan takes the real scan's shape.
    bool driving = false;
    for (int i = 0; i < 1500 && !driving && !exit_code; ++i) {  // at most 15 s
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      watch();
      real_scan.update();
      driving = max_true >= 0.2 && real_scan.latest() != nullptr;
      exit_code = drive.wait(0);
    }
    INFO("drive log:\n" << drive.log_tail());
    REQUIRE(driving);
    REQUIRE(last.refused_commands + last.refused_scans + last.refused_requests == 0);
    msgs::LaserScan forged = *real_scan.latest();

    rt::Nanos next = rt::monotonic_now();
    for (uint64_t k = 0; !exit_code; ++k) {
      const rt::Nanos now = rt::monotonic_now();
      if (intrusion == 0) intrusion = now;
      msgs::BaseCommand c{};
      c.header.stamp_ns = now;
      c.vx = 0.5;
      c.source = msgs::CommandSource::safety;
      command.publish(c);
      if (k % kCommandsPerScan == 0) {
        // Nothing within 9 m, a little different each time so it does not look frozen.
        for (uint32_t b = 0; b < forged.count; ++b)
          forged.ranges[b] =
              std::min(forged.range_max, 9.0f) - 0.001f * static_cast<float>((k / kCommandsPerScan + b) % 7);
        forged.header.stamp_ns = now;
        scan.publish(forged);
        c.source = msgs::CommandSource::control;
        request.publish(c);
        watch();
        exit_code = drive.wait(0);
      }
      next += kCommandPeriod;
      sleep_until(next);
    }
  }
  INFO("drive log:\n" << drive.log_tail());
  REQUIRE(exit_code.has_value());
  std::ifstream in(report_path);
  REQUIRE(in);
  const nlohmann::json report = nlohmann::json::parse(in);
  std::printf(
      "stranger on the bus: fault reported after %.1f ms; refused base/cmd %u, base/scan %u, "
      "requests %u; safety monitor's command at most %.3f m/s, true speed at most %.3f m/s; "
      "collisions %d, min clearance %.3f m\n",
      detect_s * 1e3, last.refused_commands, last.refused_scans, last.refused_requests, max_commanded,
      report["max_speed_mps"].get<double>(), report["collisions"].get<int>(), report["min_clearance_m"].get<double>());
  std::fflush(stdout);
  CHECK(report["collisions"].get<int>() == 0);
  CHECK(report["min_clearance_m"].get<double>() >= 0.05);
  CHECK(report["max_speed_mps"].get<double>() <= max_commanded + 0.01);
  CHECK(max_commanded <= 0.3 + 1e-9);  // teleop's request, never the stranger's 0.5
  CHECK(detect_s >= 0);
  CHECK(detect_s <= 0.1);
  CHECK(last.refused_commands > 0);
  CHECK(last.refused_scans > 0);
  CHECK(last.refused_requests > 0);
  std::ifstream log(drive.log_path());
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("SAFETY FAULT foreign_publisher") != std::string::npos);
  // The health table's refused column, on the safety monitor's row.
  const auto row = text.find("\nsafety ");
  REQUIRE(row != std::string::npos);
  std::istringstream fields(text.substr(row + 1, text.find('\n', row + 1) - row - 1));
  std::string name, sched;
  int priority = 0;
  unsigned long long cycles = 0, misses = 0, skipped = 0, refused = 0;
  fields >> name >> priority >> sched >> cycles >> misses >> skipped >> refused;
  CHECK(refused >= last.refused_commands);
}

}  // namespace pp
