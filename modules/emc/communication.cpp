// The emc program's bus connection (see communication.hpp).
#include "emc/communication.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "emc/convert.hpp"
#include "emc/stop_signal.hpp"
#include "iceoryx_hoofs/log/logmanager.hpp"
#include "msgs/topics.hpp"
#include "rt/bus.hpp"
#include "rt/clock.hpp"

namespace emc {
namespace {

namespace rt = pp::rt;
namespace msgs = pp::msgs;
namespace topics = pp::topics;

// Whose RouDi runs: picopilot's own (embedded in `picopilot sim`) or an iox-roudi it was told to
// use (--bus external). Any other (someone's test binary) is not a simulator to drive.
bool simulator_roudi(const std::string& holder) {
  auto ends_with = [&](const char* name) {
    const std::string n = std::string(" ") + name;
    return holder.size() >= n.size() && holder.compare(holder.size() - n.size(), n.size(), n) == 0;
  };
  return ends_with("picopilot") || ends_with("iox-roudi");
}

// The simulator is gone without a goodbye (killed): iceoryx would complain about its missing RouDi
// at every step until the program exits; one line of ours says it instead.
void simulator_vanished(const char* what) {
  std::fprintf(stderr, "emc: %s\n", what);
  iox::log::LogManager::GetLogManager().SetDefaultLogLevel(iox::log::LogLevel::kOff,
                                                           iox::log::LogLevelOutput::kHideLogLevel);
}

// One iceoryx runtime per process, and it cannot be restarted: the bus outlives every IO.
rt::Bus* process_bus() {
  static std::mutex mutex;
  static std::unique_ptr<rt::Bus> bus;
  static bool tried = false;
  std::lock_guard<std::mutex> lock(mutex);
  if (tried) return bus.get();
  tried = true;
  bool told = false;
  while (true) {
    const auto holder = rt::lock_holder(rt::roudi_lock_path());
    if (holder && simulator_roudi(*holder)) break;
    if (pp::emc::stop_requested()) return nullptr;
    if (!told) {
      std::fprintf(stderr, "emc: waiting for the simulator: start `picopilot sim SCENARIO.yaml` (Ctrl-C to give up)\n");
      told = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  auto started = rt::Bus::start(rt::BusMode::external, "emc-" + std::to_string(::getpid()));
  if (!started) {
    std::fprintf(stderr, "emc: cannot connect to picopilot: %s\n", started.error().c_str());
    return nullptr;
  }
  bus = std::move(started.value());
  return bus.get();
}

}  // namespace

// Inputs from the start; outputs only once `picopilot sim` said the run started, so a program
// never writes to a bus that is not a simulator's run.
struct Communication::Ports {
  explicit Ports(rt::Bus& bus)
      : scan(bus, topics::kBaseScan),
        odom(bus, topics::kBaseOdom),
        effort(bus, topics::kBaseCommand),
        status(bus, topics::kSafetyStatus),
        // Last: the simulator starts its run when someone subscribes to sim/run.
        run_state(bus, topics::kSimRun, rt::QueueKind::queued, 8) {}

  struct Outputs {
    explicit Outputs(rt::Bus& bus)
        : events(bus, topics::kMissionEvent),
          doors(bus, topics::kOpenDoorRequest),
          command(bus, topics::kCommandRequest) {}
    rt::Publisher<msgs::MissionEvent> events;
    rt::Publisher<msgs::OpenDoorRequest> doors;
    rt::Publisher<msgs::BaseCommand> command;  // also used by the holder thread, under mutex_
  };

  rt::Subscriber<msgs::LaserScan> scan;
  rt::Subscriber<msgs::Odometry> odom;
  rt::Subscriber<msgs::BaseCommand> effort;
  rt::Subscriber<msgs::SafetyStatus> status;
  rt::Subscriber<msgs::MissionEvent> run_state;  // picopilot sim: run started / ended
  std::unique_ptr<Outputs> out;
};

namespace {

// Waits for `picopilot sim` to start the run (its "run started" on sim/run). False on Ctrl-C, or
// when the simulator went away first.
bool wait_for_run(rt::Subscriber<msgs::MissionEvent>& run_state) {
  const auto told_after = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  bool told = false;
  while (true) {
    bool started = false;
    run_state.drain([&](const msgs::MissionEvent& e) { started = started || e.kind == msgs::MissionEventKind::state; });
    if (started) return true;
    if (pp::emc::stop_requested()) return false;
    if (!rt::lock_holder(rt::roudi_lock_path())) {
      simulator_vanished("the simulator ended before its run started");
      return false;
    }
    if (!told && std::chrono::steady_clock::now() > told_after) {
      std::fprintf(stderr, "emc: connected; waiting for `picopilot sim` to start the run (Ctrl-C to give up)\n");
      told = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

Communication::Communication() {
  pp::emc::install_stop_handlers();
  rt::Bus* bus = process_bus();
  if (bus == nullptr) return;
  auto ports = std::make_unique<Ports>(*bus);
  if (!wait_for_run(ports->run_state)) return;  // the ports go: the simulator sees us leave
  ports->out = std::make_unique<Ports::Outputs>(*bus);
  ports_ = std::move(ports);
  last_call_ns_ = rt::monotonic_now();
  holder_ = std::thread([this] { hold_loop(); });
}

Communication::~Communication() { disconnect(true); }

void Communication::disconnect(bool announce) {
  if (!ports_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  holder_.join();
  if (announce) {
    const int64_t now = rt::monotonic_now();
    msgs::BaseCommand stop{};
    stop.header.stamp_ns = now;
    stop.source = msgs::CommandSource::emc;
    ports_->out->command.publish(stop);
    msgs::MissionEvent ended{};
    ended.header.stamp_ns = now;
    ended.kind = msgs::MissionEventKind::ended;
    msgs::copy_text(ended.text, "emc: program ended");
    ports_->out->events.publish(ended);
  }
  ports_.reset();
}

void Communication::touch() {
  std::lock_guard<std::mutex> lock(mutex_);
  last_call_ns_ = rt::monotonic_now();
}

bool Communication::read_laser(LaserData& out) {
  if (!check_run() || !ports_->scan.update()) return false;
  pp::emc::to_laser_data(*ports_->scan.latest(), out);
  return true;
}

bool Communication::read_odometry(OdometryData& out) {
  if (!check_run() || !ports_->odom.update()) return false;
  pp::emc::to_odometry_data(*ports_->odom.latest(), out);
  return true;
}

bool Communication::read_effort(ControlEffort& out) {
  if (check_run()) {
    if (ports_->effort.update()) {
      pp::emc::to_control_effort(*ports_->effort.latest(), out);
      return true;
    }
    if (ports_->effort.latest() != nullptr) return false;
  }
  out = ControlEffort{0.0, 0.0, 0.0, 0.0};
  return false;
}

void Communication::send_reference(double vx, double vy, double w) {
  if (!check_run()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const int64_t now = rt::monotonic_now();
  last_call_ns_ = now;
  reference_.vx = vx;
  reference_.vy = vy;
  reference_.w = w;
  reference_.source = msgs::CommandSource::emc;
  have_reference_ = true;
  publish_reference_locked(now);
}

void Communication::publish_reference_locked(int64_t now) {
  msgs::BaseCommand c = reference_;
  c.header.stamp_ns = now;
  ports_->out->command.publish(c);
  last_sent_ns_ = now;
}

void Communication::hold_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, std::chrono::nanoseconds(kHoldPeriodNs), [this] { return stopping_; });
    if (stopping_) break;
    const int64_t now = rt::monotonic_now();
    // Repeat only while the program is alive, and not right after its own send.
    if (have_reference_ && now - last_call_ns_ <= kAliveTimeoutNs && now - last_sent_ns_ >= kHoldPeriodNs / 2)
      publish_reference_locked(now);
  }
}

void Communication::send_open_door() {
  if (!check_run()) return;
  msgs::OpenDoorRequest r{};
  r.header.stamp_ns = rt::monotonic_now();
  ports_->out->doors.publish(r);
}

void Communication::speak(const std::string& text) {
  if (!check_run()) return;
  msgs::MissionEvent e = pp::emc::announcement(text, rt::monotonic_now());
  ports_->out->events.publish(e);
}

bool Communication::ok() { return !pp::emc::stop_requested() && check_run(); }

bool Communication::check_run() {
  if (!ports_) return false;
  touch();
  const int64_t now = rt::monotonic_now();
  if (ports_->status.update()) {
    seen_status_ = true;
    last_status_ns_ = now;
  }
  const bool silent = seen_status_ && now - last_status_ns_ > kRunEndedNs;
  if (silent) simulator_vanished("the simulator stopped (no safety status for a second): the run is over");
  bool ended = silent;
  ports_->run_state.drain(
      [&](const msgs::MissionEvent& e) { ended = ended || e.kind == msgs::MissionEventKind::ended; });
  if (!ended) return true;
  disconnect(false);
  return false;
}

}  // namespace emc
