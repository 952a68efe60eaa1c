// RunWatch: what the operator sees of a run while it runs.
#include "system/run_watch.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

#include "msgs/topics.hpp"
#include "rt/service_notify.hpp"

namespace pp::system {
namespace {

uint64_t refusals(const msgs::SafetyStatus& s) noexcept {
  return uint64_t{s.refused_commands} + s.refused_scans + s.refused_odometry + s.refused_requests;
}

// What the base and the safety monitor refused from a publisher they do not obey.
std::string refusal_line(const msgs::SafetyStatus& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "SAFETY FAULT foreign_publisher: refused base/cmd %u, base/scan %u, base/odom %u, "
                "request %u (from publishers the base and the safety monitor do not obey)",
                s.refused_commands, s.refused_scans, s.refused_odometry, s.refused_requests);
  return line;
}

// Says `text` with espeak-ng if it is installed, without waiting for it (never required).
void speak(const char* text) {
  static const bool available = ::access("/usr/bin/espeak-ng", X_OK) == 0;
  if (!available) return;
  char* const argv[] = {const_cast<char*>("espeak-ng"), const_cast<char*>(text), nullptr};
  pid_t pid = 0;
  if (::posix_spawn(&pid, "/usr/bin/espeak-ng", nullptr, nullptr, argv, environ) == 0) {
    std::thread([pid] { ::waitpid(pid, nullptr, 0); }).detach();
  }
}

}  // namespace

RunWatch::RunWatch(rt::Bus& bus, const Graph& graph, const scenario::Scenario& scenario, const RunOptions& options,
                   const std::atomic<bool>& interrupted)
    : graph_(graph),
      options_(options),
      interrupted_(interrupted),
      events_(bus, topics::kMissionEvent, rt::QueueKind::queued, 64),
      safety_status_(bus, topics::kSafetyStatus),
      limit_s_(options.teleop ? std::min(scenario.time_limit_s, options.teleop->total_s() + options.settle_s)
                              : scenario.time_limit_s),
      next_progress_(options.progress_period_s) {}

bool RunWatch::operator()(double t) {
  if (options_.on_watch) options_.on_watch(t);
  events_.drain([&](const msgs::MissionEvent& e) {
    if (e.kind == msgs::MissionEventKind::announcement) {
      // The simulator prints the speech; in real time it is also spoken where espeak-ng exists.
      if (options_.clocking == Clocking::realtime) speak(e.text);
      return;
    }
    std::printf("[%7.2f s] %s\n", t, e.text);
    rt::notify_status(e.text);  // systemctl status shows the mission's last decision
    if (e.kind == msgs::MissionEventKind::success || e.kind == msgs::MissionEventKind::failure ||
        e.kind == msgs::MissionEventKind::ended) {
      over_ = true;
      succeeded_ = e.kind == msgs::MissionEventKind::success;
    }
  });
  safety_status_.update();
  // A stray publisher is told at once, then at most once a second while it keeps at it.
  if (const msgs::SafetyStatus* s = safety_status_.latest();
      s != nullptr && refusals(*s) != refusals_told_ && t - refusals_told_t_ >= 1.0) {
    refusals_told_ = refusals(*s);
    refusals_told_t_ = t;
    const std::string line = refusal_line(*s);
    std::printf("[%7.2f s] %s\n", t, line.c_str());
    rt::notify_status(line);
  }
  if (graph_.ros && graph_.ros->state() != link_) {
    link_ = graph_.ros->state();
    const std::string line = std::string("robot link: ") + ros_link::to_string(link_);
    std::printf("[%7.2f s] %s\n", t, line.c_str());
    rt::notify_status(line);  // systemctl status shows that the robot went away, or came back
  }
  if (!options_.quiet && t >= next_progress_) {
    next_progress_ += options_.progress_period_s;
    const msgs::SafetyStatus* s = safety_status_.latest();
    if (graph_.sim) {
      const Pose2 p = graph_.sim->world().pose();
      std::printf("[%7.2f s] robot (%.2f, %.2f, %+.2f)  safety %s  clearance %.2f m\n", t, p.x, p.y, p.theta,
                  s ? msgs::to_string(s->state) : "-", s ? s->min_clearance : 0.0);
    } else if (graph_.ros) {
      std::printf("[%7.2f s] robot link %s  safety %s  clearance %.2f m\n", t, ros_link::to_string(link_),
                  s ? msgs::to_string(s->state) : "-", s ? s->min_clearance : 0.0);
    } else {
      std::printf("[%7.2f s] safety %s  clearance %.2f m\n", t, s ? msgs::to_string(s->state) : "-",
                  s ? s->min_clearance : 0.0);
    }
  }
  std::fflush(stdout);
  return over_ || t >= limit_s_ || interrupted_.load();
}

}  // namespace pp::system
