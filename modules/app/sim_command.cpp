// "picopilot sim SCENARIO": the scenario's world (simulator, safety monitor, perception, referee)
// without picopilot's own controller, for a program outside picopilot that drives the robot over
// the bus, above all a course team's emc program built against libemc-framework (modules/emc).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "app/run_common.hpp"
#include "app/signals.hpp"
#include "msgs/topics.hpp"
#include "rt/bus.hpp"

namespace pp::app {
namespace {

// How long the program gets to let go of the bus after the run ended. The bus daemon (RouDi) runs
// inside picopilot: once it is gone, a program still using the bus is aborted by iceoryx.
constexpr auto kLeaveTimeout = std::chrono::seconds(3);
// After its ports are gone the program still deregisters from RouDi as it exits.
constexpr auto kLeaveGrace = std::chrono::milliseconds(300);

// The run's side of the link with the program: the program subscribes to sim/run (emc::IO does so
// last, once its other ports exist), so "someone subscribes to sim/run" means "a program is here".
// That also works when a program leaves without saying so (exit() past its IO): iceoryx removes
// the ports of a process that ends normally. A killed program goes unnoticed (RouDi runs without
// process monitoring); the safety monitor stops the robot 0.2 s after its requests stop.
struct ProgramLink {
  std::unique_ptr<rt::Publisher<msgs::MissionEvent>> run;
  std::thread watcher;
  std::atomic<bool> run_over{false};

  void publish(msgs::MissionEventKind kind, const char* text) {
    msgs::MissionEvent e{};
    e.header.stamp_ns = rt::monotonic_now();
    e.kind = kind;
    msgs::copy_text(e.text, text);
    run->publish(e);
  }

  // Before the clock starts: wait until a program connects (or Ctrl-C), then watch that it stays.
  void wait_for_program(rt::Bus& bus) {
    run = std::make_unique<rt::Publisher<msgs::MissionEvent>>(bus, topics::kSimRun);
    std::printf("waiting for a program to connect, e.g. an emc program (Ctrl-C to stop)\n");
    std::fflush(stdout);
    while (!run->has_subscribers() && !stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (stop_requested()) return;
    std::printf("a program connected: the run starts\n");
    std::fflush(stdout);
    publish(msgs::MissionEventKind::state, "picopilot sim: run started");
    watcher = std::thread([this] {
      while (!run_over.load()) {
        if (!run->has_subscribers()) {
          std::printf("the program left the bus\n");
          std::fflush(stdout);
          system::interrupt();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }

  // After the clock stopped: tell the program (emc::IO::ok() turns false) and give it time to go;
  // then the ports go, before the bus does.
  void release_program() {
    run_over.store(true);
    if (watcher.joinable()) watcher.join();
    if (!run) return;
    if (run->has_subscribers()) {
      publish(msgs::MissionEventKind::ended, "picopilot sim: run ended");
      const auto until = std::chrono::steady_clock::now() + kLeaveTimeout;
      while (run->has_subscribers() && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (run->has_subscribers()) {
        std::printf("the program is still on the bus %lld s after the run ended; it loses the bus now\n",
                    static_cast<long long>(kLeaveTimeout.count()));
        std::fflush(stdout);
      }
    }
    std::this_thread::sleep_for(kLeaveGrace);
    run.reset();
  }
};

int run_sim(const Args& args) {
  auto scenario = scenario_positional(args);
  if (!scenario) return kExitUsage;
  auto link = std::make_shared<ProgramLink>();
  system::RunOptions options;
  options.external_controller = true;  // the program publishes control/cmd
  options.before_start = [link](rt::Bus& bus) { link->wait_for_program(bus); };
  options.after_stop = [link](rt::Bus&) { link->release_program(); };
  return run_and_judge(args, *scenario, options);
}

const bool registered = register_command({
    "sim",
    "simulate a scenario's world for an outside program (a course emc program) to drive",
    "Starts the simulator, the safety monitor, perception and the referee for SCENARIO.yaml, but\n"
    "not picopilot's controller, and waits for a program to connect to the bus: a course program\n"
    "built against libemc-framework (emc::IO) connects when it creates its IO. The run's clock\n"
    "starts then. The program's base references pass through the safety monitor (limits, the\n"
    "5 cm stop); speak() is printed as 'Pico says: ...' and judged by the referee with the true\n"
    "pose; sendOpendoorRequest() opens a closed door the robot stands in front of.\n"
    "The run ends when the program ends (its IO is destroyed, or it leaves the bus), at the\n"
    "scenario's time_limit_s, or on Ctrl-C; then the program's IO::ok() turns false, it gets 3 s\n"
    "to let go of the bus, and the referee's verdict is printed (and written with --report).\n"
    "Exit status: 0 success, 1 the run failed (e.g. a collision), 2 bad input.",
    realtime_run_options(),
    "SCENARIO.yaml",
    run_sim,
});

}  // namespace
}  // namespace pp::app
