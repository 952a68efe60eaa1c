// picopilot over ROS, process against process, as on the robot computer: a roscore of the test's
// own on a free loopback port, `picopilot ros-sim` as the robot, and picopilot with --base ros
// (the two-process setup of the systemd units, or one process). The verdict is ros-sim's referee.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../support/child_process.hpp"
#include "../support/fake_systemd.hpp"
#include "../support/ros_master.hpp"
#include "../support/roudi_wait.hpp"
#include "rt/bus.hpp"

namespace pp {
namespace {

using test::ChildProcess;
using Clock = std::chrono::steady_clock;

constexpr const char* kScenarios = PICOPILOT_SOURCE_DIR "/maps/scenarios/";
constexpr const char* kRoudiConfig = PICOPILOT_SOURCE_DIR "/config/roudi.toml";

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

std::string test_dir(const std::string& name) {
  std::string dir =
      std::filesystem::temp_directory_path().string() + "/picopilot_ros_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool log_has(const ChildProcess& p, const std::string& text) {
  std::ifstream in(p.log_path());
  for (std::string line; std::getline(in, line);)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

// Waits up to timeout_s for `text` in the process's log.
bool wait_for_log(const ChildProcess& p, const std::string& text, double timeout_s) {
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < until) {
    if (log_has(p, text)) return true;
    sleep_ms(20);
  }
  return false;
}

// Waits up to timeout_s for p to exit while reading what the picopilot process sends "systemd":
// a datagram queue holds only a few, and a full one blocks the sender's main thread.
std::optional<int> wait_reading(ChildProcess& p, double timeout_s, test::FakeSystemd& systemd,
                                std::vector<std::string>& notes) {
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    for (const std::string& m : systemd.receive_all()) notes.push_back(m);
    if (auto status = p.wait(0.02)) return status;
    if (Clock::now() >= until) return std::nullopt;
  }
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json();
  return nlohmann::json::parse(in, nullptr, false);
}

ChildProcess ros_sim(const std::string& scenario, const std::string& report, const std::string& log) {
  return ChildProcess({PICOPILOT_EXE, "ros-sim", std::string(kScenarios) + scenario, "--quiet", "--report", report},
                      log);
}

// The referee's verdict: no contact, 5 cm kept, every requested cabinet accepted.
void check_clean(const nlohmann::json& r) {
  REQUIRE(r.is_object());
  INFO(r.dump(1));
  CHECK(r["success"].get<bool>());
  CHECK(r["collisions"].get<int>() == 0);
  CHECK(r["min_clearance_m"].get<double>() >= 0.05);
  CHECK(r["cabinets_visited"] == r["cabinets_requested"]);
}

}  // namespace

TEST_CASE("over ROS, two processes as the units run them: the hospital demo succeeds in ros-sim") {
  const std::string dir = test_dir("hospital");
  test::RosMaster master(dir);
  REQUIRE(master.up());
  REQUIRE_FALSE(rt::lock_holder(rt::roudi_lock_path()).has_value());
  ChildProcess roudi({"/usr/bin/iox-roudi", "-c", kRoudiConfig}, dir + "/roudi.log");
  REQUIRE(test::wait_for_roudi(5.0));

  const std::string scenario = std::string(kScenarios) + "hospital_demo.yaml";
  ChildProcess robot = ros_sim("hospital_demo.yaml", dir + "/report.json", dir + "/ros_sim.log");
  test::FakeSystemd safety_systemd("ros_safety");
  ChildProcess safety({PICOPILOT_EXE, "safety", scenario, "--base", "ros", "--quiet"}, dir + "/safety.log",
                      {"NOTIFY_SOCKET=" + safety_systemd.path()});
  std::vector<std::string> notes;
  wait_reading(safety, 3.0, safety_systemd, notes);
  REQUIRE(wait_for_log(safety, "robot link: ok", 30));
  ChildProcess controller({PICOPILOT_EXE, "controller", scenario, "--quiet"}, dir + "/controller.log");

  const auto robot_status = wait_reading(robot, 240, safety_systemd, notes);
  INFO("ros-sim:\n"
       << robot.log_tail() << "\nsafety:\n"
       << safety.log_tail() << "\ncontroller:\n"
       << controller.log_tail());
  REQUIRE(robot_status.has_value());
  CHECK(*robot_status == 0);
  check_clean(read_json(dir + "/report.json"));
  CHECK(controller.wait(20) == std::optional<int>(0));  // "mission succeeded"
  CHECK(wait_reading(safety, 20, safety_systemd, notes) == std::optional<int>(0));
  // The safety process told "systemd" that the robot over ROS is there.
  bool ready = false, link_ok = false;
  for (const std::string& m : notes) {
    ready = ready || m == "READY=1";
    link_ok = link_ok || m == "STATUS=robot link: ok";
  }
  CHECK(ready);
  CHECK(link_ok);
}

TEST_CASE("over ROS, one process: an escape room is escaped in ros-sim") {
  const std::string dir = test_dir("escape");
  test::RosMaster master(dir);
  REQUIRE(master.up());
  ChildProcess robot = ros_sim("escape_1.yaml", dir + "/report.json", dir + "/ros_sim.log");
  ChildProcess pilot({PICOPILOT_EXE, "escape", "--base", "ros", "--quiet"}, dir + "/picopilot.log");
  const auto robot_status = robot.wait(240);
  INFO("ros-sim:\n" << robot.log_tail() << "\npicopilot:\n" << pilot.log_tail());
  REQUIRE(robot_status.has_value());
  CHECK(*robot_status == 0);
  check_clean(read_json(dir + "/report.json"));
  CHECK(pilot.wait(20) == std::optional<int>(0));
}

TEST_CASE("over ROS: picopilot drive at a wall at full speed stops before 5 cm") {
  const std::string dir = test_dir("drive");
  test::RosMaster master(dir);
  REQUIRE(master.up());
  ChildProcess robot = ros_sim("drive_wall.yaml", dir + "/report.json", dir + "/ros_sim.log");
  ChildProcess pilot({PICOPILOT_EXE, "drive", std::string(kScenarios) + "drive_wall.yaml", "--cmd", "0.5,0,0",
                      "--duration", "8", "--base", "ros", "--quiet"},
                     dir + "/picopilot.log");
  const auto pilot_status = pilot.wait(60);
  robot.signal(SIGINT);  // a drive has no end of its own: the run is over when picopilot is
  const auto robot_status = robot.wait(20);
  INFO("ros-sim:\n" << robot.log_tail() << "\npicopilot:\n" << pilot.log_tail());
  REQUIRE(pilot_status.has_value());
  REQUIRE(robot_status.has_value());
  const nlohmann::json r = read_json(dir + "/report.json");
  REQUIRE(r.is_object());
  INFO(r.dump(1));
  CHECK(r["collisions"].get<int>() == 0);
  CHECK(r["min_clearance_m"].get<double>() >= 0.05);
  CHECK(r["min_clearance_m"].get<double>() <= 0.15);  // it did drive up to the wall
  CHECK(r["max_speed_mps"].get<double>() > 0.25);
}

TEST_CASE("over ROS: the robot goes away mid-run and comes back, and the controller goes on") {
  const std::string dir = test_dir("robot_lost");
  test::RosMaster master(dir);
  REQUIRE(master.up());
  ChildProcess first = ros_sim("hospital_demo.yaml", dir + "/first.json", dir + "/first.log");
  test::FakeSystemd systemd("ros_lost");
  ChildProcess pilot({PICOPILOT_EXE, "hospital", "--base", "ros", "--quiet"}, dir + "/picopilot.log",
                     {"NOTIFY_SOCKET=" + systemd.path()});
  std::vector<std::string> notes;
  REQUIRE(wait_for_log(first, "the clock starts", 30));
  wait_reading(pilot, 4.0, systemd, notes);  // localizing in the start area
  INFO("picopilot:\n" << pilot.log_tail());
  first.signal(SIGKILL);
  const auto killed = Clock::now();
  REQUIRE(first.wait(5).has_value());
  // The fault, as systemd's status shows it.
  double detected_s = -1;
  while (detected_s < 0 && Clock::now() - killed < std::chrono::seconds(3)) {
    for (const std::string& m : systemd.receive_all()) {
      if (detected_s < 0 && m.rfind("STATUS=robot link: lost", 0) == 0)
        detected_s = std::chrono::duration<double>(Clock::now() - killed).count();
    }
    sleep_ms(5);
  }
  std::printf("robot gone: the fault reported after %.3f s\n", detected_s);
  CHECK(detected_s >= 0);
  CHECK(detected_s <= 0.5);
  REQUIRE_FALSE(pilot.wait(0).has_value());  // still there, waiting for the robot
  notes.clear();                             // what follows is after the loss

  ChildProcess second = ros_sim("hospital_demo.yaml", dir + "/second.json", dir + "/second.log");
  const auto second_status = wait_reading(second, 240, systemd, notes);
  INFO("ros-sim:\n" << second.log_tail());
  REQUIRE(second_status.has_value());
  CHECK(*second_status == 0);
  check_clean(read_json(dir + "/second.json"));
  CHECK(wait_reading(pilot, 20, systemd, notes) == std::optional<int>(0));
  CHECK(std::count(notes.begin(), notes.end(), std::string("STATUS=robot link: ok")) == 1);  // back
}

}  // namespace pp

namespace pp {

TEST_CASE("over ROS: the ROS master restarts with the robot, and picopilot registers again") {
  const std::string dir = test_dir("master_restart");
  test::RosMaster master(dir);
  REQUIRE(master.up());
  auto first = std::make_unique<ChildProcess>(
      std::vector<std::string>{PICOPILOT_EXE, "ros-sim", std::string(kScenarios) + "drive_open.yaml", "--quiet"},
      dir + "/first.log");
  test::FakeSystemd systemd("ros_master");
  ChildProcess pilot({PICOPILOT_EXE, "drive", std::string(kScenarios) + "drive_open.yaml", "--cmd", "0,0,0.5",
                      "--duration", "40", "--base", "ros", "--quiet"},
                     dir + "/picopilot.log", {"NOTIFY_SOCKET=" + systemd.path()});
  std::vector<std::string> notes;
  REQUIRE(wait_for_log(*first, "the clock starts", 30));
  wait_reading(pilot, 2.0, systemd, notes);
  INFO("picopilot:\n" << pilot.log_tail());
  const auto seen = [&](const std::string& status) {
    return std::find(notes.begin(), notes.end(), "STATUS=" + status) != notes.end();
  };
  master.stop();
  wait_reading(pilot, 2.0, systemd, notes);
  CHECK(seen("robot link: lost: no ROS master"));
  // The robot's software starts again, with a master of its own on the same port.
  first.reset();
  REQUIRE(master.start());
  notes.clear();
  ChildProcess second({PICOPILOT_EXE, "ros-sim", std::string(kScenarios) + "drive_open.yaml", "--quiet", "--report",
                       dir + "/second.json"},
                      dir + "/second.log");
  for (int i = 0; i < 150 && !seen("robot link: ok"); ++i) wait_reading(pilot, 0.1, systemd, notes);
  CHECK(seen("robot link: ok"));
  wait_reading(pilot, 3.0, systemd, notes);  // the robot turns again
  second.signal(SIGINT);
  REQUIRE(second.wait(20).has_value());
  const nlohmann::json r = read_json(dir + "/second.json");
  REQUIRE(r.is_object());
  INFO(r.dump(1));
  CHECK(r["collisions"].get<int>() == 0);
  CHECK(r["max_turn_rps"].get<double>() > 0.3);
  pilot.signal(SIGINT);
  CHECK(wait_reading(pilot, 20, systemd, notes).has_value());
}

}  // namespace pp
