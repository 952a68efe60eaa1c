// Bus across processes: an external iox-roudi started with config/roudi.toml (without it the
// external bus says what to do; with it the embedded bus refuses to start a second RouDi, naming
// it), and recovery after a process holding the embedded RouDi was killed.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "msgs/all.hpp"
#include "rt/bus.hpp"

using namespace pp;

namespace {
// iox-roudi as a child process, terminated (SIGTERM) when this goes out of scope or we die.
class RouDiProcess {
 public:
  RouDiProcess() {
    const std::string config = std::string(PICOPILOT_SOURCE_DIR) + "/config/roudi.toml";
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, STDOUT_FILENO);
      execlp("iox-roudi", "iox-roudi", "-c", config.c_str(), "-m", "off", "-l", "error", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~RouDiProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  bool wait_ready() const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < until) {
      if (rt::lock_holder(rt::roudi_lock_path())) return true;
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) return false;  // it died
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

 private:
  pid_t pid_ = -1;
};

// Runs f in a forked child (an iceoryx runtime cannot be shut down inside a process, and iox-roudi
// signals its clients when it stops); returns the child's exit code. The child leaves with exit(),
// so the runtime's destructor deregisters it from RouDi.
int in_child(const std::function<int()>& f) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) std::exit(f());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
}  // namespace

TEST_CASE("bus external: without a RouDi it says how to start one", "[bus][external]") {
  REQUIRE_FALSE(rt::lock_holder(rt::roudi_lock_path()));
  auto bus = rt::Bus::start(rt::BusMode::external, "picopilot_ext_test");
  REQUIRE_FALSE(bus.ok());
  CHECK(bus.error() ==
        "bus: no iceoryx RouDi is running on this machine (/tmp/iox-unique-roudi.lock is not "
        "held); start one with 'iox-roudi -c config/roudi.toml' or use --bus embedded");
}

TEST_CASE("bus external: iox-roudi running: embedded is refused, external connects", "[bus][external]") {
  RouDiProcess roudi;
  REQUIRE(roudi.wait_ready());

  auto embedded = rt::Bus::start(rt::BusMode::embedded, "picopilot_ext_test");
  REQUIRE_FALSE(embedded.ok());
  CHECK_THAT(embedded.error(), Catch::StartsWith("bus: another iceoryx RouDi is running on this machine "
                                                 "(/tmp/iox-unique-roudi.lock held by pid ") &&
                                   Catch::Contains(" iox-roudi); stop it or use --bus external"));

  const int code = in_child([] {
    auto bus = rt::Bus::start(rt::BusMode::external, "picopilot_ext_test");
    if (!bus.ok()) return 10;
    rt::Publisher<msgs::LaserScan> pub(**bus, topics::kBaseScan);
    rt::Subscriber<msgs::LaserScan> sub(**bus, topics::kBaseScan);
    if (!rt::wait_subscribed({&sub}, 5000)) return 11;
    msgs::LaserScan scan;
    scan.count = 1000;
    scan.ranges[999] = 3.5f;
    if (!pub.publish(scan)) return 12;  // the external RouDi's pools hold a scan
    if (!sub.update()) return 13;
    if (sub.latest()->count != 1000 || sub.latest()->ranges[999] != 3.5f) return 14;
    msgs::Path path;
    path.count = msgs::Path::kMaxPoses;
    rt::Publisher<msgs::Path> path_pub(**bus, topics::kPath);
    if (!path_pub.publish(path)) return 15;
    return 0;
  });
  CHECK(code == 0);
}

TEST_CASE("bus: an embedded RouDi starts again after a process holding one was killed", "[bus]") {
  REQUIRE_FALSE(rt::lock_holder(rt::roudi_lock_path()));
  const int killed = in_child([] {
    auto bus = rt::Bus::start(rt::BusMode::embedded, "picopilot_crash_test");
    if (!bus.ok()) return 10;
    rt::Publisher<msgs::Odometry> pub(**bus, topics::kBaseOdom);
    msgs::Odometry m;
    pub.publish(m);
    raise(SIGKILL);  // no cleanup: shared memory and lock files stay behind
    return 11;
  });
  CHECK(killed == 128 + SIGKILL);
  CHECK_FALSE(rt::lock_holder(rt::roudi_lock_path()));  // the kernel released the lock
  const int again = in_child([] {
    auto bus = rt::Bus::start(rt::BusMode::embedded, "picopilot_crash_test");
    if (!bus.ok()) return 20;
    rt::Publisher<msgs::Odometry> pub(**bus, topics::kBaseOdom);
    rt::Subscriber<msgs::Odometry> sub(**bus, topics::kBaseOdom);
    if (!rt::wait_subscribed({&sub}, 5000)) return 21;
    msgs::Odometry m;
    m.x = 2.0;
    if (!pub.publish(m) || !sub.update() || sub.latest()->x != 2.0) return 22;
    return 0;
  });
  CHECK(again == 0);
}
