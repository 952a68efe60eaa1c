// The stress tests' support: RSS, the stress-ng child and histogram tables.
#include "stress_support.hpp"

#include <malloc.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "rt/histogram.hpp"

namespace pp::test {

long rss_kb() {
  // Free heap the allocator keeps for reuse is not growth; give it back first, so that what
  // stays resident is what is still allocated (a leak survives this, a cache does not).
  ::malloc_trim(0);
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  FAIL("no VmRSS line in /proc/self/status");
  return -1;
}

const rt::Task& task_named(const std::vector<const rt::Task*>& tasks, const std::string& name) {
  for (const rt::Task* t : tasks) {
    if (t->spec().name == name) return *t;
  }
  FAIL("the run has no task named " << name);
  throw std::logic_error("unreachable");
}

std::string StressNg::find() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string candidate = (dir.empty() ? "." : dir) + "/stress-ng";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::string StressNg::start(const std::string& path, const std::vector<std::string>& args) {
  if (pid_ > 0) return "stress-ng already started";
  // Everything the child needs is built before fork(): between fork and exec a multithreaded
  // process may only make async-signal-safe calls.
  std::vector<std::string> words{path};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return std::string("fork failed: ") + std::strerror(errno);
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);  // the test died before prctl
    ::execv(path.c_str(), argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so the group exists before stop() could signal it
  pid_ = pid;
  exited_ = false;
  // A bad option or a missing binary ends it at once; give it a moment to show that.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  if (!running()) {
    std::ostringstream why;
    why << path << " ended at once (";
    if (WIFEXITED(status_))
      why << "exit status " << WEXITSTATUS(status_);
    else if (WIFSIGNALED(status_))
      why << "signal " << WTERMSIG(status_);
    why << ")";
    return why.str();
  }
  return {};
}

bool StressNg::running() {
  if (pid_ <= 0 || exited_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    exited_ = true;
    status_ = status;
    return false;
  }
  return r == 0;
}

void StressNg::stop() noexcept {
  if (pid_ <= 0) return;
  // SIGTERM first: stress-ng then ends its workers and reports; SIGKILL the group if it dawdles.
  ::kill(-pid_, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (!exited_ && std::chrono::steady_clock::now() < until) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_)
      exited_ = true;
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(-pid_, SIGKILL);  // workers left over in the group, if any
  if (!exited_) ::waitpid(pid_, nullptr, 0);
  exited_ = true;
  pid_ = -1;
}

namespace {

// Values recorded below `bound` ns. The histogram shows no buckets, only percentile(), but the
// largest rank whose percentile lies below a bucket boundary is exactly that count (2^k ns is
// always a bucket boundary).
uint64_t count_below(const rt::Histogram& h, rt::Nanos bound) {
  const uint64_t n = h.count();
  uint64_t lo = 0, hi = n;
  while (lo < hi) {
    const uint64_t mid = lo + (hi - lo + 1) / 2;
    if (h.percentile(100.0 * static_cast<double>(mid) / static_cast<double>(n)) < bound)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

constexpr int kFirstBin = 10;  // 2^10 ns, about 1 us
constexpr int kLastBin = 23;   // 2^23 ns, about 8.4 ms
// 2^k ns in microseconds (u) and milliseconds (m), k = kFirstBin..kLastBin.
constexpr const char* kBinLabels[] = {"<1u",   "<2u",   "<4u",   "<8u",   "<16u",  "<33u",  "<66u",
                                      "<131u", "<262u", "<524u", "<1.0m", "<2.1m", "<4.2m", "<8.4m"};
static_assert(sizeof kBinLabels / sizeof kBinLabels[0] == kLastBin - kFirstBin + 1);

void print_table(std::ostream& out, const char* title, const std::vector<const rt::Task*>& tasks,
                 const rt::Histogram& (*histogram)(const rt::Task&)) {
  char cell[64];
  out << title << " (cycles per bin; bin k holds values below 2^k ns)\n";
  std::snprintf(cell, sizeof cell, "%-14s", "task");
  out << cell;
  for (const char* label : kBinLabels) {
    std::snprintf(cell, sizeof cell, " %6s", label);
    out << cell;
  }
  out << "   more\n";
  for (const rt::Task* t : tasks) {
    const rt::Histogram& h = histogram(*t);
    std::snprintf(cell, sizeof cell, "%-14.14s", t->spec().name.c_str());
    out << cell;
    uint64_t below_previous = 0;
    for (int k = kFirstBin; k <= kLastBin; ++k) {
      const uint64_t below = count_below(h, int64_t{1} << k);
      std::snprintf(cell, sizeof cell, " %6llu", static_cast<unsigned long long>(below - below_previous));
      out << cell;
      below_previous = below;
    }
    std::snprintf(cell, sizeof cell, " %6llu\n", static_cast<unsigned long long>(h.count() - below_previous));
    out << cell;
  }
}

const rt::Histogram& wakeup_of(const rt::Task& t) { return t.stats().wakeup; }
const rt::Histogram& exec_of(const rt::Task& t) { return t.stats().exec; }

}  // namespace

void print_latency_histograms(std::ostream& out, const std::vector<const rt::Task*>& tasks) {
  print_table(out, "wake-up latency, timer cycles", tasks, wakeup_of);
  print_table(out, "execution time, all cycles", tasks, exec_of);
}

}  // namespace pp::test
