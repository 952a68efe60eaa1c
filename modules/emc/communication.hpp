// emc::Communication: an emc program's connection to picopilot's bus (the course framework named
// its ROS connection so). It joins the running RouDi as an external iceoryx runtime "emc-<pid>",
// reads base/scan, base/odom, base/cmd (the control effort), safety/status and sim/run, and writes
// control/cmd (source emc), mission/event announcements and sim/open_door. It only connects to a
// RouDi of picopilot's (or an iox-roudi), never to some test binary's. Subscribing to sim/run
// (last) is what `picopilot sim` waits for before it starts the run's clock; the publishers are
// made only once "run started" came back on sim/run, so nothing is written to a bus that is not a
// simulator's run.
//
// The end of a run: the simulator publishes "ended" on sim/run and waits a moment for the program
// to leave the bus (the bus daemon, RouDi, lives in the simulator's process and takes the shared
// memory with it). Every IO call looks for it (or for a safety status silent for kRunEndedNs, if
// the simulator died); then ok() turns false and the connection closes at once, so the program may
// take its time to end. Destroying the Communication ends the run from the program's side: a zero
// reference and MissionEvent ended on mission/event, then the ports go.
//
// The course simulator kept applying the last base reference until a new one came; picopilot's
// safety monitor stops the robot when requests stop for 0.2 s. A holder thread bridges the two:
// it repeats the last reference every 50 ms, but only while the program keeps calling into IO
// (kAliveTimeout), so a program that hangs or dies still gets its robot stopped.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "emc/data.h"
#include "emc/odom.h"
#include "msgs/base_command.hpp"

namespace emc {

class Communication {
 public:
  static constexpr int64_t kAliveTimeoutNs = 1'000'000'000;  // program calls into IO at least this often
  static constexpr int64_t kHoldPeriodNs = 50'000'000;       // the holder's repeat period
  static constexpr int64_t kRunEndedNs = 1'000'000'000;      // no safety status this long: run over

  // Waits for a RouDi (the simulator) unless Ctrl-C; connected() says whether it worked.
  Communication();
  // Stops the robot (zero reference) and announces the program's end (MissionEvent ended).
  ~Communication();
  Communication(const Communication&) = delete;
  Communication& operator=(const Communication&) = delete;

  bool connected() const noexcept { return ports_ != nullptr; }

  bool read_laser(LaserData& out);
  bool read_odometry(OdometryData& out);
  bool read_effort(ControlEffort& out);
  void send_reference(double vx, double vy, double w);
  void send_open_door();
  void speak(const std::string& text);
  bool ok();

 private:
  struct Ports;
  void touch();
  // The program's thread, at every call: notes that the program is alive, and disconnects when
  // the run has ended. False once disconnected.
  bool check_run();
  // Ends the connection: the holder stops and the ports go (the simulator sees the program leave).
  // announce: first a zero reference and MissionEvent ended (the program ends the run).
  void disconnect(bool announce);
  void publish_reference_locked(int64_t now);  // mutex_ held
  void hold_loop();

  std::unique_ptr<Ports> ports_;
  // Shared with the holder thread, under mutex_.
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool have_reference_ = false;
  pp::msgs::BaseCommand reference_{};
  int64_t last_call_ns_ = 0;
  int64_t last_sent_ns_ = 0;
  std::thread holder_;
  // The program's thread only.
  bool seen_status_ = false;
  int64_t last_status_ns_ = 0;
};

}  // namespace emc
