// Starting and stopping the bus: the embedded RouDi (iceoryx single-process pattern) with our small
// mempools, a runtime attached to an external iox-roudi, or the in-process topics; and the checks that turn iceoryx's
// fatal "RouDi still running" paths into plain errors before iceoryx can meet them.
#include "rt/bus.hpp"

#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "iceoryx_hoofs/error_handling/error_handling.hpp"
#include "iceoryx_hoofs/log/logmanager.hpp"
#include "iceoryx_hoofs/posix_wrapper/posix_access_rights.hpp"
#include "iceoryx_posh/iceoryx_posh_config.hpp"
#include "iceoryx_posh/internal/mepoo/segment_manager.hpp"
#include "iceoryx_posh/internal/roudi/roudi.hpp"
#include "iceoryx_posh/roudi/iceoryx_roudi_components.hpp"
#include "iceoryx_posh/runtime/posh_runtime.hpp"
#include "iceoryx_posh/runtime/posh_runtime_single_process.hpp"

namespace pp::rt {

namespace {
std::atomic<bool> g_bus_exists{false};
std::atomic<int> g_bus_mode{-1};  // the BusMode of the Bus that exists, -1: none
std::atomic<bool> g_external_used{false};

// iceoryx prints its start-up chatter ("Reserving N bytes ...", "RouDi is ready") on the standard
// streams whatever the log level; keep it off while the bus starts.
class QuietStreams {
 public:
  QuietStreams() : out_(std::cout.rdbuf(nullptr)), err_(std::cerr.rdbuf(nullptr)), log_(std::clog.rdbuf(nullptr)) {}
  ~QuietStreams() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
    std::clog.rdbuf(log_);
    std::cout.clear();
    std::cerr.clear();
    std::clog.clear();
  }

 private:
  std::streambuf* out_;
  std::streambuf* err_;
  std::streambuf* log_;
};

bool valid_app_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string lock_path_for(const std::string& name) { return "/tmp/" + name + ".lock"; }

// The pid holding an flock on the file with this inode, from /proc/locks (0 if not found).
long flock_owner(ino_t inode) {
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    if (line.find("->") != std::string::npos || line.find("FLOCK") == std::string::npos) continue;
    std::istringstream in(line);
    std::string id, type, mode, rw, dev;
    long pid = 0;
    in >> id >> type >> mode >> rw >> pid >> dev;
    const auto colon = dev.rfind(':');
    if (colon == std::string::npos) continue;
    if (std::strtoull(dev.c_str() + colon + 1, nullptr, 10) == inode) return pid;
  }
  return 0;
}

std::string user_name(uid_t uid) {
  const passwd* p = ::getpwuid(uid);
  return p != nullptr ? std::string(p->pw_name) : "uid " + std::to_string(uid);
}

std::string group_name(gid_t gid) {
  const group* g = ::getgrgid(gid);
  return g != nullptr ? std::string(g->gr_name) : "gid " + std::to_string(gid);
}

std::string socket_path(const std::string& name) {
  return std::string(iox::platform::IOX_UDS_SOCKET_PATH_PREFIX) + name;
}

// Why this user cannot start or join the bus although no RouDi holds it, in words: a file iceoryx
// must create belongs to another user (left by a run as that user, or put there to block the bus;
// in /tmp and /dev/shm only its owner may replace it), or the running RouDi's socket does not let
// this user in. Nothing when all is well. Start-up only.
std::optional<std::string> access_problem(BusMode mode, const std::string& app_name) {
  std::vector<std::string> ours = {lock_path_for(app_name), socket_path(app_name)};
  if (mode == BusMode::embedded) {
    const std::string group = iox::posix::PosixGroup::getGroupOfCurrentProcess().getName().c_str();
    ours.insert(ours.end(), {roudi_lock_path(), socket_path(iox::roudi::IPC_CHANNEL_ROUDI_NAME),
                             lock_path_for(iox::roudi::IPC_CHANNEL_ROUDI_NAME),
                             std::string("/dev/shm/") + iox::roudi::SHM_NAME, "/dev/shm/" + group});
  }
  for (const std::string& path : ours) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || st.st_uid == ::geteuid()) continue;
    return "bus: " + path + " belongs to " + user_name(st.st_uid) + ", not to " + user_name(::geteuid()) +
           ", so iceoryx cannot create it: it is left from a run as " + user_name(st.st_uid) +
           " or put there to block the bus; remove it (as root) or run as " + user_name(st.st_uid);
  }
  if (mode == BusMode::external) {
    const std::string roudi = socket_path(iox::roudi::IPC_CHANNEL_ROUDI_NAME);
    struct stat st {};
    if (::stat(roudi.c_str(), &st) != 0) return std::nullopt;  // no RouDi: Bus::start says so
    if (::access(roudi.c_str(), W_OK) != 0) {
      return "bus: the RouDi running here (user " + user_name(st.st_uid) + ") does not let " + user_name(::geteuid()) +
             " in: its socket " + roudi + " is for user " + user_name(st.st_uid) + " and group " +
             group_name(st.st_gid) + " only; add this user to group " + group_name(st.st_gid) +
             " and run with it as the primary group (sg " + group_name(st.st_gid) + " -c '...')";
    }
    // RouDi answers through a socket this process makes (mode 660, its primary group): a RouDi
    // of another user can write to it only through that group (iceoryx would wait 60 s, then abort).
    if (st.st_uid != 0 && st.st_uid != ::geteuid() && st.st_gid != ::getegid()) {
      return "bus: the RouDi running here (user " + user_name(st.st_uid) + ") could not answer " +
             user_name(::geteuid()) + ": run with " + group_name(st.st_gid) + " as the primary group (sg " +
             group_name(st.st_gid) + " -c '...')";
    }
  }
  return std::nullopt;
}

std::string process_name(long pid) {
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name;
}
}  // namespace

const char* to_string(BusMode mode) noexcept {
  switch (mode) {
    case BusMode::embedded:
      return "embedded";
    case BusMode::external:
      return "external";
    case BusMode::in_process:
      return "in_process";
  }
  return "?";
}

std::optional<BusMode> process_bus_mode() noexcept {
  const int mode = g_bus_mode.load();
  if (mode < 0) return std::nullopt;
  return static_cast<BusMode>(mode);
}

std::optional<BusMode> parse_bus_mode(const std::string& text) noexcept {
  if (text == "embedded") return BusMode::embedded;
  if (text == "external") return BusMode::external;
  return std::nullopt;
}

const std::vector<MemPool>& bus_mempools() {
  // Sized for our messages (sizes without the ~40-byte chunk header): small state messages
  // (<= 128 B), MissionEvent (~150 B), LaserScan (~4.2 KB) and Obstacles (~4.6 KB), Path (~12.4 KB).
  // Counts cover history + every subscriber's queue + held samples + loans, with a wide margin.
  static const std::vector<MemPool> pools = {
      {128, 1024},
      {256, 256},
      {8192, 128},
      {16384, 48},
  };
  return pools;
}

uint32_t mempool_for(std::size_t bytes) {
  for (const MemPool& p : bus_mempools()) {
    if (bytes <= p.payload_bytes) return p.payload_bytes;
  }
  return 0;
}

std::string roudi_lock_path() {
  return std::string(iox::platform::IOX_LOCK_FILE_PATH_PREFIX) + iox::roudi::ROUDI_LOCK_NAME + ".lock";
}

std::optional<std::string> lock_holder(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 && errno == EACCES) {
    // Another user's lock (RouDi keeps it for its own user): it may hold it; iceoryx will tell.
    struct stat st {};
    const std::string owner = ::stat(path.c_str(), &st) == 0 ? user_name(st.st_uid) : "another user";
    return "held or left by " + owner + " (this user may not read it)";
  }
  if (fd < 0) return std::nullopt;  // no lock file: no one has ever held it or it was removed
  std::optional<std::string> holder;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) {
      struct stat st {};
      long pid = ::fstat(fd, &st) == 0 ? flock_owner(st.st_ino) : 0;
      if (pid == static_cast<long>(::getpid())) {
        holder = "held by this process";
      } else if (pid > 0) {
        holder = "held by pid " + std::to_string(pid) + " " + process_name(pid);
      } else {
        holder = "held by another process";
      }
    }
  } else {
    ::flock(fd, LOCK_UN);
  }
  ::close(fd);
  return holder;
}

iox::capro::ServiceDescription service_for(const char* topic_name) {
  return {"picopilot", iox::capro::IdString_t(iox::cxx::TruncateToCapacity, topic_name), "v1"};
}

// RouDi with a way to run its discovery step (which also removes destroyed ports) on demand; the
// process manager behind m_prcMgr is a smart_lock, so this is safe beside RouDi's own thread.
class EmbeddedRouDi final : public iox::roudi::RouDi {
 public:
  using RouDi::RouDi;
  void discover_now() noexcept { m_prcMgr->run(); }
};

struct Bus::Embedded {
  std::unique_ptr<iox::roudi::IceOryxRouDiComponents> components;
  std::unique_ptr<EmbeddedRouDi> roudi;
  std::unique_ptr<iox::runtime::PoshRuntimeSingleProcess> runtime;

  ~Embedded() {
    QuietStreams quiet;
    runtime.reset();
    roudi.reset();
    components.reset();
  }
};

Bus::Bus(BusMode mode, std::string app_name) : mode_(mode), app_name_(std::move(app_name)) {}

Bus::~Bus() {
  embedded_.reset();
  local_.reset();
  g_bus_mode.store(-1);
  g_bus_exists.store(false);
}

pp::Result<std::unique_ptr<Bus>> Bus::start(BusMode mode, const std::string& app_name,
                                            const std::vector<MemPool>& extra_pools) {
  if (!valid_app_name(app_name)) {
    return pp::Error{"bus: invalid application name '" + app_name +
                     "' (1 to 64 characters of a-z, A-Z, 0-9, '_', '-')"};
  }
  if (mode == BusMode::in_process) {
    // Nothing outside this process: no RouDi, no lock files, no shared memory to check.
    if (g_bus_exists.exchange(true)) {
      return pp::Error{"bus: a Bus already exists in this process (one per process)"};
    }
    std::unique_ptr<Bus> bus(new Bus(mode, app_name));
    bus->local_ = std::make_unique<inproc::Registry>();
    g_bus_mode.store(static_cast<int>(mode));
    return pp::Result<std::unique_ptr<Bus>>(std::move(bus));
  }
  const std::string roudi_lock = roudi_lock_path();
  const auto roudi_holder = lock_holder(roudi_lock);
  if (mode == BusMode::embedded && roudi_holder) {
    return pp::Error{"bus: another iceoryx RouDi is running on this machine (" + roudi_lock + " " + *roudi_holder +
                     "); stop it or use --bus external"};
  }
  if (mode == BusMode::external && !roudi_holder) {
    return pp::Error{"bus: no iceoryx RouDi is running on this machine (" + roudi_lock +
                     " is not held); start one with 'iox-roudi -c config/roudi.toml' or use "
                     "--bus embedded"};
  }
  if (const auto holder = lock_holder(lock_path_for(app_name))) {
    return pp::Error{"bus: another process is already connected to iceoryx as '" + app_name + "' (" +
                     lock_path_for(app_name) + " " + *holder + ")"};
  }
  if (const auto problem = access_problem(mode, app_name)) return pp::Error{*problem};
  if (g_bus_exists.exchange(true)) {
    return pp::Error{"bus: a Bus already exists in this process (one per process)"};
  }
  if (mode == BusMode::external && g_external_used.exchange(true)) {
    g_bus_exists.store(false);
    return pp::Error{"bus: the external iceoryx runtime can be started once per process"};
  }

  auto& logs = iox::log::LogManager::GetLogManager();
  logs.SetDefaultLogLevel(iox::log::LogLevel::kError, iox::log::LogLevelOutput::kHideLogLevel);
  std::unique_ptr<Bus> bus(new Bus(mode, app_name));
  {
    QuietStreams quiet;
    // iceoryx's own report of a fatal error would go to the silenced streams, leaving only an
    // assertion: name the error on stderr, then abort as iceoryx does (an abnormal exit, which
    // systemd's Restart=on-abnormal restarts).
    const auto named_errors = iox::ErrorHandler::setTemporaryErrorHandler(
        [&app_name](const iox::Error error, const std::function<void()>&, const iox::ErrorLevel level) {
          if (level == iox::ErrorLevel::MODERATE) return;
          std::fprintf(stderr, "picopilot: iceoryx failed while connecting as '%s': %s\n", app_name.c_str(),
                       iox::ErrorHandler::toString(error));
          std::abort();
        });
    const iox::RuntimeName_t name(iox::cxx::TruncateToCapacity, app_name.c_str());
    if (mode == BusMode::embedded) {
      iox::mepoo::MePooConfig pools;
      for (const MemPool& p : bus_mempools()) pools.addMemPool({p.payload_bytes, p.count});
      for (const MemPool& p : extra_pools) pools.addMemPool({p.payload_bytes, p.count});
      iox::RouDiConfig_t config;
      const auto group = iox::posix::PosixGroup::getGroupOfCurrentProcess().getName();
      config.m_sharedMemorySegments.push_back({group, group, pools});
      auto e = std::make_unique<Embedded>();
      e->components = std::make_unique<iox::roudi::IceOryxRouDiComponents>(config);
      e->roudi = std::make_unique<EmbeddedRouDi>(
          e->components->rouDiMemoryManager, e->components->portManager,
          iox::roudi::RouDi::RoudiStartupParameters{iox::roudi::MonitoringMode::OFF, false});
      e->runtime = std::make_unique<iox::runtime::PoshRuntimeSingleProcess>(name);
      bus->embedded_ = std::move(e);
    } else {
      iox::runtime::PoshRuntime::initRuntime(name);
    }
  }
  logs.SetDefaultLogLevel(iox::log::LogLevel::kWarn, iox::log::LogLevelOutput::kHideLogLevel);
  g_bus_mode.store(static_cast<int>(mode));
  return pp::Result<std::unique_ptr<Bus>>(std::move(bus));
}

void Bus::settle() noexcept {
  if (local_) return;  // in-process ports leave their topic when destroyed
  if (embedded_) {
    embedded_->roudi->discover_now();
  } else {
    std::this_thread::sleep_for(2 * std::chrono::milliseconds(iox::roudi::DISCOVERY_INTERVAL.toMilliseconds()) +
                                std::chrono::milliseconds(20));
  }
}

std::optional<uint64_t> Bus::used_chunks() const {
  if (!embedded_) return std::nullopt;
  auto segments = embedded_->components->rouDiMemoryManager.segmentManager();
  if (!segments.has_value()) return std::nullopt;
  // Our one segment is the one this process's user writes (start() made it for its group).
  auto info =
      (*segments)->getSegmentInformationWithWriteAccessForUser(iox::posix::PosixUser::getUserOfCurrentProcess());
  if (!info.m_memoryManager.has_value()) return std::nullopt;
  const iox::mepoo::MemoryManager& memory = info.m_memoryManager->get();
  uint64_t used = 0;
  for (uint32_t i = 0; i < memory.getNumberOfMemPools(); ++i) used += memory.getMemPoolInfo(i).m_usedChunks;
  return used;
}

bool wait_subscribed(const std::vector<const SubscriberBase*>& subscribers, int64_t timeout_ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    bool all = true;
    for (const SubscriberBase* s : subscribers) all = all && s->subscribed();
    if (all) return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace pp::rt
