// One POSIX thread per task. Periodic tasks sleep to absolute release times; triggered tasks wait
// on their WaitSet (rt/waitset.hpp) with the time to their next release as timeout. Real-time
// scheduling is requested and, where refused or failing, replaced by SCHED_OTHER with a single
// warning that names every cause (degraded mode). Memory is prepared as a real-time process does at start-up
// (as cactus-rt does): locked (mlockall), never given back to the system by malloc (no trimming,
// no mmap'd chunks, so a free and a later malloc in a loop never page-fault), with a heap reserve
// faulted in once. The first release is fixed once every thread has set itself up.
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "rt/bus.hpp"
#include "rt/executor.hpp"
#include "rt/log.hpp"

namespace pp::rt {

namespace {
constexpr Nanos kStopSlice = 100 * kNanosPerMilli;  // longest sleep between stop checks
constexpr Nanos kSimPoll = 1 * kNanosPerMilli;      // WaitSet poll (real time) on a SimClock
constexpr Nanos kStartDelay = 10 * kNanosPerMilli;  // first release after the last thread is ready

std::atomic<bool> g_memory_locked{false};
// Faulted in once after mlockall and kept by malloc (no trimming): later allocations below it
// take no page fault. Start-up code allocates far more; the loops allocate nothing.
constexpr std::size_t kHeapReserveBytes = 8u << 20;

// After mlockall: malloc keeps what it has and never maps chunks of its own; the reserve is
// touched once. The cause, if malloc refused a setting.
std::string prepare_heap() {
  std::string refused;
  if (mallopt(M_TRIM_THRESHOLD, -1) != 1) refused = "mallopt(M_TRIM_THRESHOLD)";
  if (mallopt(M_MMAP_MAX, 0) != 1) refused += std::string(refused.empty() ? "" : ", ") + "mallopt(M_MMAP_MAX)";
  if (char* reserve = static_cast<char*>(std::malloc(kHeapReserveBytes))) {
    for (std::size_t i = 0; i < kHeapReserveBytes; i += 4096) reinterpret_cast<volatile char*>(reserve)[i] = 0;
    std::free(reserve);
  }
  return refused;
}

bool cpu_available(int cpu) {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return false;
  return CPU_ISSET(cpu, &set);
}
}  // namespace

struct RealtimeExecutor::Worker {
  RealtimeExecutor* executor = nullptr;
  Task* task = nullptr;
  pthread_t thread{};
  bool started = false;
  bool use_cpu = false;
  std::atomic<WaitSet*> waitset{nullptr};
};

RealtimeExecutor::RealtimeExecutor(RtPolicy policy, Clock& clock) : policy_(std::move(policy)), clock_(clock) {}

RealtimeExecutor::~RealtimeExecutor() {
  request_stop();
  for (auto& w : workers_) {
    if (w->started) pthread_join(w->thread, nullptr);
    w->started = false;
  }
}

void RealtimeExecutor::add(Task& task) {
  tasks_.push_back(&task);
  auto w = std::make_unique<Worker>();
  w->executor = this;
  w->task = &task;
  workers_.push_back(std::move(w));
}

void RealtimeExecutor::warn(const std::string& text) {
  warnings_.fetch_add(1);
  if (policy_.warn) {
    policy_.warn(text);
  } else {
    std::fprintf(stderr, "picopilot: warning: %s\n", text.c_str());
  }
}

int RealtimeExecutor::create_thread(Worker& w, bool fifo) {
  const TaskSpec& spec = w.task->spec();
  if (fifo && policy_.simulate_no_permission) return EPERM;
  if (fifo && policy_.simulate_fifo_error != 0 && &w == workers_.front().get()) return policy_.simulate_fifo_error;
  pthread_attr_t attr;
  if (const int rc = pthread_attr_init(&attr); rc != 0) return rc;
  // The first failing attribute call decides; the thread is then not created with wrong settings.
  int rc = pthread_attr_setstacksize(&attr, std::max<std::size_t>(spec.stack_bytes, PTHREAD_STACK_MIN));
  if (rc == 0 && w.use_cpu) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(spec.cpu, &set);
    rc = pthread_attr_setaffinity_np(&attr, sizeof set, &set);
  }
  sched_param param{};
  if (fifo) {
    param.sched_priority =
        std::clamp(spec.priority, sched_get_priority_min(SCHED_FIFO), sched_get_priority_max(SCHED_FIFO));
  }
  if (rc == 0) rc = pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
  if (rc == 0) rc = pthread_attr_setschedpolicy(&attr, fifo ? SCHED_FIFO : SCHED_OTHER);
  if (rc == 0) rc = pthread_attr_setschedparam(&attr, &param);
  if (rc != 0) {
    pthread_attr_destroy(&attr);
    return rc;
  }
  rc = pthread_create(
      &w.thread, &attr,
      [](void* arg) -> void* {
        auto* worker = static_cast<Worker*>(arg);
        worker->executor->thread_main(*worker);
        return nullptr;
      },
      &w);
  pthread_attr_destroy(&attr);
  return rc;
}

namespace {
// mlockall once per process, then the heap prepared; the cause if either was refused.
std::string lock_memory(const RtPolicy& policy) {
  if (!policy.realtime || !policy.lock_memory || g_memory_locked.load()) return {};
  const int rc = policy.simulate_no_permission ? EPERM : (mlockall(MCL_CURRENT | MCL_FUTURE) == 0 ? 0 : errno);
  if (rc != 0) return std::string("mlockall: ") + std::strerror(rc);
  g_memory_locked.store(true);
  return prepare_heap();
}
}  // namespace

std::string RealtimeExecutor::start_threads() {
  std::string refused;
  bool fifo = policy_.realtime;
  for (auto& w : workers_) {
    const TaskSpec& spec = w->task->spec();
    w->use_cpu = spec.cpu >= 0 && cpu_available(spec.cpu);
    if (spec.cpu >= 0 && !w->use_cpu) {
      warn("task '" + spec.name + "': CPU " + std::to_string(spec.cpu) + " is not available; running it on any CPU");
    }
    int rc = fifo ? create_thread(*w, true) : EPERM;
    if (fifo && rc == EPERM) {
      // Refused: every thread falls back to SCHED_OTHER, including those already started.
      fifo = false;
      refused += std::string(refused.empty() ? "" : "; ") + "SCHED_FIFO: " + std::strerror(EPERM);
      for (auto& other : workers_) {
        if (!other->started) continue;
        sched_param param{};
        if (const int err = pthread_setschedparam(other->thread, SCHED_OTHER, &param); err != 0) {
          refused += "; task '" + other->task->spec().name + "' kept SCHED_FIFO: " + std::strerror(err);
        }
        other->task->stats().sched.store(SchedMode::degraded);
      }
    }
    if (fifo && rc != 0) {
      // Any other failure: this thread runs SCHED_OTHER, and the warning says why.
      refused += std::string(refused.empty() ? "" : "; ") + "task '" + spec.name +
                 "': SCHED_FIFO thread: " + std::strerror(rc);
    }
    SchedMode mode = SchedMode::fifo;
    if (rc != 0) {
      rc = create_thread(*w, false);
      mode = policy_.realtime ? SchedMode::degraded : SchedMode::other;
    }
    if (rc != 0) {
      warn("task '" + spec.name + "': cannot create its thread: " + std::strerror(rc));
      continue;
    }
    w->task->stats().sched.store(mode);
    w->started = true;
  }
  return refused;
}

void RealtimeExecutor::release_threads() {
  const auto started = static_cast<std::size_t>(
      std::count_if(workers_.begin(), workers_.end(), [](const auto& w) { return w->started; }));
  {
    std::unique_lock<std::mutex> lock(mutex_);
    start_.wait(lock, [&] { return stop_.load() || ready_ == started; });
    t0_ = clock_.now() + (clock_.simulated() ? 0 : kStartDelay);
    released_ = true;
  }
  start_.notify_all();
}

void RealtimeExecutor::run() {
  if (stop_.load() || running_.exchange(true)) return;
  std::string refused = lock_memory(policy_);  // what real-time feature was refused, for the one warning
  // Not a warning (that is for refused scheduling): the threads run as asked, only their wake-ups
  // may be slower out of deep idle states.
  const CpuDmaLatency dma(policy_.realtime && !policy_.simulate_no_permission ? policy_.cpu_dma_latency_us : -1);
  dma_held_.store(dma.held());
  if (!dma.error().empty()) log_info("real-time executor: %s; CPUs may use deep idle states", dma.error().c_str());
  const std::string threads_refused = start_threads();
  refused += std::string(refused.empty() || threads_refused.empty() ? "" : "; ") + threads_refused;
  if (!refused.empty()) {
    degraded_.store(true);
    warn("real-time scheduling not (fully) available (" + refused +
         "); running with SCHED_OTHER, reported as degraded. Run as root or grant CAP_SYS_NICE "
         "and CAP_IPC_LOCK (or raise the rtprio and memlock limits) for real-time threads.");
  }
  release_threads();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    stopped_.wait(lock, [&] { return stop_.load(); });
  }
  for (auto& w : workers_) {
    if (w->started) pthread_join(w->thread, nullptr);
    w->started = false;
  }
  running_.store(false);
}

void RealtimeExecutor::request_stop() noexcept {
  stop_.store(true);
  clock_.interrupt();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& w : workers_) {
      if (WaitSet* ws = w->waitset.load()) ws->mark_for_destruction();
    }
  }
  stopped_.notify_all();
  start_.notify_all();
}

bool RealtimeExecutor::sleep_to(Nanos t) noexcept {
  while (!stop_.load(std::memory_order_relaxed)) {
    const Nanos now = clock_.now();
    if (now >= t) return true;
    clock_.sleep_until(clock_.simulated() ? t : std::min(t, now + kStopSlice));
  }
  return false;
}

void RealtimeExecutor::thread_main(Worker& w) noexcept {
  Task& task = *w.task;
  const TaskSpec& spec = task.spec();
  char name[16];
  std::snprintf(name, sizeof name, "%s", spec.name.c_str());
  pthread_setname_np(pthread_self(), name);

  std::unique_ptr<WaitSet> waitset;
  if (!task.triggers().empty()) {
    waitset = std::make_unique<WaitSet>();
    for (SubscriberBase* s : task.triggers()) {
      if (!s->attach(*waitset)) {
        log_error("task '%s': cannot attach topic '%s' to its WaitSet", spec.name.c_str(), s->topic());
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    w.waitset.store(waitset.get());
    if (stop_.load()) waitset->mark_for_destruction();
  }
  CycleTimer timer(spec.period, spec.deadline, spec.period_is_fallback);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    ++ready_;
    start_.notify_all();
    start_.wait(lock, [&] { return released_ || stop_.load(); });
    timer.start(t0_);
  }

  while (!stop_.load(std::memory_order_relaxed)) {
    const Nanos release = timer.next_release();
    if (waitset) {
      const Nanos now = clock_.now();
      // Wait even if old data is pending: a sample that came since the last cycle has latched the
      // WaitSet, so only a task that ignores its trigger's data waits here (until the release).
      if (now < release) {
        const Nanos timeout = clock_.simulated() ? kSimPoll : std::min(release - now, kStopSlice);
        waitset->timed_wait(timeout);
        if (!timer.due(clock_.now()) && !task.triggered()) continue;
      }
    } else if (!sleep_to(release)) {
      break;
    }
    if (stop_.load(std::memory_order_relaxed)) break;
    run_cycle(task, timer, clock_, clock_.now());
  }

  if (waitset) {
    std::lock_guard<std::mutex> lock(mutex_);
    w.waitset.store(nullptr);
  }
}

}  // namespace pp::rt
