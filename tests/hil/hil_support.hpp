#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drivers/bus.hpp"
#include "drivers/canopen/canopen_bus.hpp"
#include "drivers/cia402/drive_state.hpp"
#include "rt/clock.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::hil {

/// A child process (posix_spawn), terminated and reaped by the destructor.
class Process {
 public:
  explicit Process(const std::vector<std::string>& argv, const std::string& stdout_path = "");
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  void kill(int signal);
  /// Waits for the process to end; its exit status (128 + signal if killed), or −1 if it still
  /// ran after `timeout_s` (it is then killed).
  int wait_exit(double timeout_s);
  int pid() const noexcept { return pid_; }

 private:
  int pid_ = -1;
};

/// A datagram socket in the place of systemd's NOTIFY_SOCKET: what a service tells systemd.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path);
  ~NotifySocket();
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;
  const std::string& path() const noexcept { return path_; }
  /// Every message received so far (each a newline-separated list of assignments).
  std::vector<std::string> messages();
  /// Drops what was received so far (before the next service starts).
  void forget() {
    messages();
    received_.clear();
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<std::string> received_;
};

/// One frame of a `candump -l` log, time on CLOCK_REALTIME as candump writes it.
struct DumpFrame {
  double t_s = 0.0;
  std::uint32_t id = 0;
  bool error = false;
  std::vector<std::uint8_t> data;
};
std::vector<DumpFrame> read_candump(const std::string& dir);
/// First frame with `id` (and controlword `cw`, for RPDOs) at or after `after_s`, or nullptr.
const DumpFrame* find_frame(const std::vector<DumpFrame>& d, std::uint32_t id, double after_s, int cw = -1);
/// Whether candump has created its log in `dir` (it does once its socket is bound).
bool has_candump_file(const std::string& dir);

/// The build's bin directory (where this test binary lives).
std::string bin_dir();
/// A fresh directory for one test's logs under $HIL_OUT (or /tmp).
std::string test_dir(const std::string& name);
/// Removes the candump logs in `dir`.
void remove_candump_logs(const std::string& dir);

/// Events the bus posts, recorded with the cycle they were raised in. RT-safe recording into a
/// preallocated array; read after the loop has stopped.
class EventLog final : public drivers::EventSink {
 public:
  struct Entry {
    std::uint64_t cycle;
    rt::Nanos mono_ns;
    rt::Severity severity;
    rt::EventCode code;
    int axis;
    double value, limit;
    std::array<std::uint8_t, 8> raw;
    std::size_t raw_len;
  };
  void post(rt::Severity severity, rt::EventCode code, int axis, double value, double limit,
            const std::uint8_t* raw, std::size_t raw_len) noexcept override;
  std::uint64_t cycle = 0;
  std::size_t size() const noexcept { return count_.load(std::memory_order_acquire); }
  const Entry& at(std::size_t i) const noexcept { return entries_[i]; }
  /// First entry with `code` (and axis, if ≥ 0), or nullptr.
  const Entry* first(rt::EventCode code, int axis = -2) const noexcept;

 private:
  static constexpr std::size_t kCapacity = 4096;
  std::array<Entry, kCapacity> entries_{};
  std::atomic<std::size_t> count_{0};  // release on post publishes the entry to a reader after join
};

/// How the test master drives its axes.
struct MasterPlan {
  drivers::OperatingMode mode = drivers::OperatingMode::kCyclicSyncPosition;
  drivers::cia402::Goal goal = drivers::cia402::Goal::kEnabled;
  double amplitude_rad = 0.0;   ///< reference q0 + A·(1 − cos(ωt)) once every axis is enabled
  double frequency_hz = 0.5;
  double velocity_rad_s = 0.0;  ///< CSV: constant target velocity once enabled
  // CST computed torque on the simulated plant's model (J, b, Coulomb) with Kp = ωn², Kd = 2ζωn
  double inertia = 0.01, viscous = 0.002, coulomb = 0.05, wn = 30.0, zeta = 1.0;
  bool group_stop_on_fault = true;
};

/// The per-cycle record the scenarios check.
struct CycleRecord {
  rt::Nanos t_k = 0;
  rt::Nanos wake_late = 0;  ///< actual wake − t_k (ns)
  drivers::BusStatus status = drivers::BusStatus::kOk;
  bool group_stop = false;
  std::array<double, drivers::kMaxAxes> q{}, ref{}, v{};
  std::array<std::uint16_t, drivers::kMaxAxes> cw{}, sw{};
  std::array<bool, drivers::kMaxAxes> fresh{};
};

/// A small CAN master under test: rt::CycleLoop + CanOpenBus + CiA 402 enabling + a reference,
/// with a group stop latched on any bus fault. Stands in for motiond until the daemon can be
/// configured with `backend: canopen`.
class TestMaster final : public rt::CycleTask {
 public:
  static constexpr std::size_t kMaxCycles = 20000;
  TestMaster(drivers::canopen::CanOpenBus& bus, const MasterPlan& plan);

  /// Runs the loop at 1 kHz on a SCHED_FIFO thread while `script` runs on the caller. Scripts
  /// pace themselves with the waits below, so a scenario's steps follow the master's cycles, not
  /// the wall clock of a slow VM, and end the run with stop_after(); without it the loop stops
  /// when the script returns (at the latest after kMaxCycles).
  void run(const std::function<void()>& script);
  /// Runs exactly `cycles` cycles.
  void run(std::uint64_t cycles);
  bool run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept override;

  /// Blocks until every axis has been Operation Enabled for `cycles` cycles. Throws, naming the
  /// first fault event, when a group stop or the end of the loop comes first: the scenario's
  /// premise is gone, and it fails at once rather than at kMaxCycles.
  void wait_enabled_for(std::uint64_t cycles) const;
  /// Blocks until `cycles` more cycles have run (or the loop ended).
  void wait_cycles(std::uint64_t cycles) const;
  /// The loop runs exactly `cycles` more cycles, counted by the loop itself.
  void stop_after(std::uint64_t cycles) noexcept;

  std::atomic<drivers::cia402::Goal> goal;
  EventLog events;
  const std::vector<CycleRecord>& records() const noexcept { return records_; }
  std::size_t cycles_run() const noexcept { return n_; }
  /// First cycle where `pred` holds for the record, or −1.
  long first_cycle(const std::function<bool(const CycleRecord&)>& pred) const;
  std::atomic<std::uint64_t> cycle_now{0};
  /// First cycle with every axis enabled, or −1.
  long enabled_at() const noexcept { return enabled_at_.load(std::memory_order_acquire); }

 private:
  drivers::canopen::CanOpenBus& bus_;
  MasterPlan plan_;
  rt::MonotonicClock clock_;
  drivers::ProcessImage image_{};
  std::vector<CycleRecord> records_;
  std::size_t n_ = 0;
  std::atomic<bool> group_stop_{false};
  std::atomic<long> enabled_at_{-1};
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> stop_at_{kMaxCycles};
  rt::Nanos t_enabled_ = 0;
  std::array<double, drivers::kMaxAxes> q0_{};
  std::array<double, drivers::kMaxAxes> prev_ref_{};
};

/// Standard parameters: `nodes` CiA 402 axes in `mode` with a mapping that fits the mode and
/// carries 1013h for the DC estimate; `compact` (CSP only) maps one 6-byte TPDO so that three
/// axes fit the 80 % bus-load limit at 1 kHz and 1 Mbit/s.
drivers::canopen::CanOpenBusParams bus_params(const std::vector<int>& nodes, drivers::OperatingMode mode,
                                              bool compact = false);

}  // namespace motion::hil
