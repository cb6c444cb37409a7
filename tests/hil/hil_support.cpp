#include "tests/hil/hil_support.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <exception>
#include <thread>

#include "drivers/canopen/socket_can_port.hpp"
#include "rt/rt_setup.hpp"

extern char** environ;

namespace motion::hil {

using drivers::cia402::DriveState;

Process::Process(const std::vector<std::string>& argv, const std::string& stdout_path) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!stdout_path.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  const int rc = posix_spawnp(&pid_, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
}

Process::~Process() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int st = 0;
    ::waitpid(pid_, &st, 0);
  }
}

void Process::kill(int signal) {
  if (pid_ <= 0) return;
  ::kill(pid_, signal);
  if (signal == SIGKILL || signal == SIGTERM) {
    int st = 0;
    ::waitpid(pid_, &st, 0);
    pid_ = -1;
  }
}

int Process::wait_exit(double timeout_s) {
  if (pid_ <= 0) return -1;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int st = 0;
  while (::waitpid(pid_, &st, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > end) {
      kill(SIGKILL);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

NotifySocket::NotifySocket(const std::string& path) : path_(path) {
  ::unlink(path.c_str());
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (fd_ < 0 || path.size() >= sizeof(addr.sun_path)) throw std::runtime_error("notify socket " + path);
  std::memcpy(addr.sun_path, path.c_str(), path.size());
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) < 0) {
    throw std::runtime_error("notify socket " + path + ": " + std::strerror(errno));
  }
}

NotifySocket::~NotifySocket() {
  if (fd_ >= 0) ::close(fd_);
  ::unlink(path_.c_str());
}

std::vector<std::string> NotifySocket::messages() {
  char buf[4096];
  for (ssize_t n; (n = ::recv(fd_, buf, sizeof(buf), 0)) > 0;) received_.emplace_back(buf, static_cast<std::size_t>(n));
  return received_;
}

std::vector<DumpFrame> read_candump(const std::string& dir) {
  std::vector<DumpFrame> out;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return out;
  std::string file;
  while (dirent* e = ::readdir(d)) {
    if (std::strncmp(e->d_name, "candump-", 8) == 0) file = dir + "/" + e->d_name;
  }
  ::closedir(d);
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    // (1797139872.091678) vcan0 605#4000100000000000
    const auto close = line.find(')');
    const auto hash = line.find('#');
    const auto space = line.rfind(' ', hash);
    if (close == std::string::npos || hash == std::string::npos || space == std::string::npos) continue;
    DumpFrame f;
    f.t_s = std::strtod(line.c_str() + 1, nullptr);
    const std::string id = line.substr(space + 1, hash - space - 1);
    const unsigned long raw = std::strtoul(id.c_str(), nullptr, 16);
    f.error = id.size() == 8 && (raw & 0x20000000UL) != 0;
    f.id = static_cast<std::uint32_t>(raw & (f.error ? 0x1FFFFFFFUL : 0x7FFUL));
    for (std::size_t i = hash + 1; i + 1 < line.size() + 1 && i + 2 <= line.size(); i += 2) {
      if (line[i] == 'R') break;
      f.data.push_back(static_cast<std::uint8_t>(std::strtoul(line.substr(i, 2).c_str(), nullptr, 16)));
    }
    out.push_back(f);
  }
  return out;
}

const DumpFrame* find_frame(const std::vector<DumpFrame>& d, std::uint32_t id, double after_s, int cw) {
  for (const auto& f : d) {
    if (f.error || f.id != id || f.t_s < after_s) continue;
    if (cw >= 0 && (f.data.size() < 2 || (f.data[0] | (f.data[1] << 8)) != cw)) continue;
    return &f;
  }
  return nullptr;
}

bool has_candump_file(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return false;
  bool found = false;
  while (dirent* e = ::readdir(d)) found = found || std::strncmp(e->d_name, "candump-", 8) == 0;
  ::closedir(d);
  return found;
}

std::string bin_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.rfind('/'));
}

void remove_candump_logs(const std::string& dir) {
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      if (std::strncmp(e->d_name, "candump-", 8) == 0) ::unlink((dir + "/" + e->d_name).c_str());
    }
    ::closedir(d);
  }
}

std::string test_dir(const std::string& name) {
  const char* base = std::getenv("HIL_OUT");
  const std::string dir = std::string(base != nullptr ? base : "/tmp") + "/" + name;
  ::mkdir(dir.c_str(), 0755);
  remove_candump_logs(dir);  // old logs would be read as this run's
  return dir;
}

void EventLog::post(rt::Severity severity, rt::EventCode code, int axis, double value, double limit,
                    const std::uint8_t* raw, std::size_t raw_len) noexcept {
  const std::size_t i = count_.load(std::memory_order_relaxed);
  if (i >= kCapacity) return;
  Entry& e = entries_[i];
  e = Entry{cycle, rt::monotonic_now(), severity, code, axis, value, limit, {}, raw_len};
  for (std::size_t k = 0; k < raw_len && k < 8; ++k) e.raw[k] = raw[k];
  count_.store(i + 1, std::memory_order_release);
}

const EventLog::Entry* EventLog::first(rt::EventCode code, int axis) const noexcept {
  for (std::size_t i = 0; i < size(); ++i) {
    if (entries_[i].code == code && (axis == -2 || entries_[i].axis == axis)) return &entries_[i];
  }
  return nullptr;
}

TestMaster::TestMaster(drivers::canopen::CanOpenBus& bus, const MasterPlan& plan)
    : goal(plan.goal), bus_(bus), plan_(plan) {
  records_.resize(kMaxCycles);
  image_.axis_count = bus.axis_count();
}

long TestMaster::first_cycle(const std::function<bool(const CycleRecord&)>& pred) const {
  for (std::size_t i = 0; i < n_; ++i) {
    if (pred(records_[i])) return static_cast<long>(i);
  }
  return -1;
}

bool TestMaster::run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes&) noexcept {
  using drivers::cia402::Goal;
  const std::size_t k = n_;
  if (k >= kMaxCycles) return false;
  events.cycle = k;
  cycle_now.store(k, std::memory_order_relaxed);
  CycleRecord& r = records_[k];
  r.t_k = timing.t_k;
  r.wake_late = timing.actual_wake - timing.t_k;
  const std::size_t faults_before = events.size();
  r.status = bus_.receive(timing.t_k, image_, events);
  bool fault_event = false;
  for (std::size_t i = faults_before; i < events.size(); ++i) {
    fault_event = fault_event || events.at(i).severity == rt::Severity::kFault;
  }
  if (plan_.group_stop_on_fault && (r.status == drivers::BusStatus::kFault || fault_event)) {
    group_stop_.store(true, std::memory_order_release);
  }
  r.group_stop = group_stop_.load(std::memory_order_relaxed);
  const Goal g = r.group_stop ? Goal::kQuickStop : goal.load(std::memory_order_relaxed);

  const std::size_t n = bus_.axis_count();
  bool all_enabled = true;
  for (std::size_t i = 0; i < n; ++i) {
    all_enabled = all_enabled && drivers::cia402::decode_state(image_.feedback[i].statusword) == DriveState::kOperationEnabled;
  }
  long enabled_at = enabled_at_.load(std::memory_order_relaxed);
  if (all_enabled && enabled_at < 0 && g == Goal::kEnabled) {
    enabled_at = static_cast<long>(k);
    t_enabled_ = timing.t_k;
    for (std::size_t i = 0; i < n; ++i) q0_[i] = image_.feedback[i].position_rad;
    enabled_at_.store(enabled_at, std::memory_order_release);
  }
  // The reference is sampled at t_k, so a skipped cycle (overrun) does not slow the trajectory.
  const double t = enabled_at >= 0 ? rt::to_seconds(timing.t_k - t_enabled_) : 0.0;
  const double w = 2.0 * M_PI * plan_.frequency_hz;
  for (std::size_t i = 0; i < n; ++i) {
    const drivers::AxisFeedback& fb = image_.feedback[i];
    drivers::AxisCommand& c = image_.command[i];
    const DriveState s = drivers::cia402::decode_state(fb.statusword);
    c.controlword = drivers::cia402::next_controlword(s, g);
    c.mode = plan_.mode;
    const double ref = enabled_at >= 0 ? q0_[i] + plan_.amplitude_rad * (1.0 - std::cos(w * t)) : fb.position_rad;
    const double ref_v = enabled_at >= 0 ? plan_.amplitude_rad * w * std::sin(w * t) : 0.0;
    const double ref_a = enabled_at >= 0 ? plan_.amplitude_rad * w * w * std::cos(w * t) : 0.0;
    c.target_position_rad = s == DriveState::kOperationEnabled ? ref : fb.position_rad;
    c.target_velocity_rad_s = s == DriveState::kOperationEnabled && enabled_at >= 0 ? plan_.velocity_rad_s : 0.0;
    if (plan_.mode == drivers::OperatingMode::kCyclicSyncTorque && enabled_at >= 0 && fb.fresh) {
      const double e = ref - fb.position_rad, ed = ref_v - fb.velocity_rad_s;
      const double kp = plan_.wn * plan_.wn, kd = 2.0 * plan_.zeta * plan_.wn;
      c.target_torque_nm = plan_.inertia * (ref_a + kp * e + kd * ed) + plan_.viscous * fb.velocity_rad_s +
                           plan_.coulomb * std::tanh(fb.velocity_rad_s / 0.01);
    } else if (!fb.fresh || enabled_at_ < 0) {
      c.target_torque_nm = 0.0;  // never act on stale feedback
    }
    r.q[i] = fb.position_rad;
    r.v[i] = fb.velocity_rad_s;
    r.ref[i] = ref;
    r.cw[i] = c.controlword;
    r.sw[i] = fb.statusword;
    r.fresh[i] = fb.fresh;
    prev_ref_[i] = ref;
  }
  // The loop wakes at t_k (shift 0): a second sleep to t_k would cost a whole timer slack in the
  // VM, so the RPDOs and SYNC follow the computation at once.
  bus_.transmit(timing.t_k, image_, events);
  ++n_;
  const bool more = !timing.shutdown_requested && n_ < stop_at_.load(std::memory_order_relaxed);
  if (!more) done_.store(true, std::memory_order_release);
  return more;
}

void TestMaster::wait_enabled_for(std::uint64_t cycles) const {
  while (!done_.load(std::memory_order_acquire) && !group_stop_.load(std::memory_order_acquire)) {
    const long on = enabled_at();
    if (on >= 0 && cycle_now.load(std::memory_order_relaxed) >= static_cast<std::uint64_t>(on) + cycles) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::string why = "the loop ended";
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events.at(i).severity != rt::Severity::kFault) continue;
    why = std::string(rt::event_name(events.at(i).code)) + " on axis " + std::to_string(events.at(i).axis) +
          " at cycle " + std::to_string(events.at(i).cycle);
    break;
  }
  throw std::runtime_error("the axes were not enabled for " + std::to_string(cycles) + " cycles before the scenario's step (" +
                           why + "): the VM could not keep the premise");
}

void TestMaster::wait_cycles(std::uint64_t cycles) const {
  const std::uint64_t until = cycle_now.load(std::memory_order_relaxed) + cycles;
  while (!done_.load(std::memory_order_acquire) && cycle_now.load(std::memory_order_relaxed) < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void TestMaster::stop_after(std::uint64_t cycles) noexcept {
  stop_at_.store(std::min<std::uint64_t>(cycle_now.load(std::memory_order_relaxed) + 1 + cycles, kMaxCycles),
                 std::memory_order_relaxed);
}

void TestMaster::run(std::uint64_t cycles) {
  stop_at_.store(std::min<std::uint64_t>(cycles, kMaxCycles), std::memory_order_relaxed);
  run([] {});
}

void TestMaster::run(const std::function<void()>& script) {
  rt::LoopConfig cfg;
  cfg.period_ns = rt::kNanosPerMilli;
  cfg.shift_ns = 0;
  cfg.overrun_limit = 0;
  rt::CycleLoop loop(clock_, cfg, *this);
  // As motiond does: memory locked (in user-mode Linux a page fault costs a host round trip),
  // the loop thread at the highest priority in the VM, its stack prefaulted. Best effort: root.
  rt::RtSettings rt_settings;
  rt_settings.priority = 90;
  rt::prepare_process(rt_settings);
  std::thread th([&loop, &rt_settings] {
    rt::prepare_current_thread(rt_settings);
    loop.run();
  });
  // The thread is joined whatever the script does: a failed injection must fail the test, not
  // terminate the process.
  std::exception_ptr failure;
  try {
    script();
  } catch (...) {
    failure = std::current_exception();
  }
  if (failure || stop_at_.load(std::memory_order_relaxed) == kMaxCycles) loop.request_stop();
  th.join();
  for (std::size_t i = 0; i < bus_.axis_count(); ++i) {
    const auto& d = bus_.diagnostics(i);
    std::printf("[ diag ] axis %zu: tpdos %llu bad %llu emcy %llu lost %d stale %d frame_fault %d\n", i,
                static_cast<unsigned long long>(d.tpdos), static_cast<unsigned long long>(d.bad_frames),
                static_cast<unsigned long long>(d.emergencies), d.lost, d.stale, d.frame_fault);
  }
  const rt::CycleStats& st = loop.stats();
  std::printf("[ diag ] cycles %zu, overruns %llu, skipped %llu, unknown frames %llu, events %zu\n", n_,
              static_cast<unsigned long long>(st.overruns), static_cast<unsigned long long>(st.skipped_cycles),
              static_cast<unsigned long long>(bus_.unknown_frames()), events.size());
  const rt::StatsSummary sum = rt::summarize(st);
  const auto us = [](rt::Nanos ns) { return static_cast<double>(ns) / 1e3; };
  std::printf("[ diag ] wake p50 %.0f p99 %.0f max %.0f us; compute p50 %.0f p99 %.0f max %.0f us\n",
              us(sum.wake_p50), us(sum.wake_p99), us(sum.wake_max), us(sum.compute_p50), us(sum.compute_p99),
              us(sum.compute_max));
  for (std::size_t k = 0, shown = 0; k < n_ && shown < 20; ++k) {
    const CycleRecord& r = records_[k];
    if (k > 0 && (r.t_k - records_[k - 1].t_k > rt::kNanosPerMilli || r.wake_late > 500 * rt::kNanosPerMicro)) {
      std::printf("[ diag ] cycle %zu: +%.2f ms since the last, woke %.0f us late\n", k,
                  us(r.t_k - records_[k - 1].t_k) / 1e3, us(r.wake_late));
      ++shown;
    }
  }
  for (std::size_t i = 0; i < events.size() && i < 12; ++i) {
    const auto& e = events.at(i);
    std::printf("[ diag ] event cycle %llu %s axis %d value %g\n", static_cast<unsigned long long>(e.cycle),
                rt::event_name(e.code), e.axis, e.value);
  }
  if (failure) std::rethrow_exception(failure);
}

drivers::canopen::CanOpenBusParams bus_params(const std::vector<int>& nodes, drivers::OperatingMode mode,
                                              bool compact) {
  drivers::canopen::CanOpenBusParams p;
  p.name = "hil";
  p.interface = "vcan0";
  p.boot_timeout_ns = 1500 * rt::kNanosPerMilli;
  // Generous: on a loaded host the VM's master can stall for hundreds of ms, and a drive that
  // loses the master's heartbeat stops (as it must), which would end the scenario early.
  p.drive_consumer_time_ns = 1000 * rt::kNanosPerMilli;
  // A VM stall of a few ms starves the drives of whole cycles; 10 missed cycles (not the usual
  // 3) keeps such a stall from ending a scenario. Row 5 checks the configured N, whatever it is.
  p.stale_after_cycles = 10;
  for (const int id : nodes) {
    drivers::canopen::CanOpenAxisParams a;
    a.name = "axis" + std::to_string(id);
    a.node_id = static_cast<std::uint8_t>(id);
    a.mode = mode;
    a.scaling.counts_per_rev = 131072.0;
    a.scaling.rated_torque_mnm = 1000;
    const std::uint16_t target = mode == drivers::OperatingMode::kCyclicSyncPosition   ? 0x607A
                                 : mode == drivers::OperatingMode::kCyclicSyncVelocity ? 0x60FF
                                                                                       : 0x6071;
    a.rpdos.push_back({{{0x6040, 0}, {target, 0}}, "hil rpdo1"});
    a.tpdos.push_back({{{0x6041, 0}, {0x6064, 0}}, "hil tpdo1"});
    if (!compact) a.tpdos.push_back({{{0x606C, 0}, {0x1013, 0}}, "hil tpdo2"});
    a.heartbeat_producer_ns = 20 * rt::kNanosPerMilli;
    a.heartbeat_consumer_ns = 100 * rt::kNanosPerMilli;
    p.axes.push_back(a);
  }
  return p;
}

}  // namespace motion::hil
