#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/ethercat/ethercat_bus.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/steered_clock.hpp"

namespace motion::netns {

/// Events the bus posts, with the cycle they came in. Preallocated: RT-safe.
class EventLog final : public drivers::EventSink {
 public:
  struct Entry {
    std::uint64_t cycle;
    rt::Severity severity;
    rt::EventCode code;
    int axis;
    double value, limit;
  };
  void post(rt::Severity s, rt::EventCode c, int axis, double value, double limit, const std::uint8_t*, std::size_t) noexcept override;
  std::uint64_t cycle = 0;
  std::size_t size() const noexcept { return n_.load(std::memory_order_acquire); }
  const Entry& at(std::size_t i) const noexcept { return log_[i]; }
  const Entry* first(rt::EventCode c) const noexcept;
  std::string describe() const;

 private:
  std::array<Entry, 1024> log_{};
  std::atomic<std::size_t> n_{0};  // release on post publishes the entry to the reader after join
};

struct CycleRecord {
  rt::Nanos t_k = 0;        ///< master time
  rt::Nanos t_k_mono = 0;   ///< where t_k fell on CLOCK_MONOTONIC
  rt::Nanos wake_late = 0;
  drivers::BusStatus status = drivers::BusStatus::kOk;
  drivers::ethercat::StartupPhase phase = drivers::ethercat::StartupPhase::kPreOp;
  double phase_error_ns = 0.0;
  std::uint64_t frames_lost = 0;
  std::array<std::uint16_t, drivers::kMaxAxes> sw{};
  std::array<double, drivers::kMaxAxes> q{}, ref{};
  bool fresh = false;
};

/// A small EtherCAT master under test: rt::CycleLoop on the bus's steered time base, SCHED_FIFO,
/// CiA 402 enabling once the bus is operational, and a CSP sine or a CST computed-torque reference.
/// Stands in for motiond until the daemon can be configured with `backend: ethercat`.
class NetnsMaster final : public rt::CycleTask {
 public:
  static constexpr std::size_t kMaxCycles = 40000;
  NetnsMaster(drivers::ethercat::EthercatBus& bus, rt::SteeredClock& clock);
  bool run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept override;
  /// Runs `cycles` cycles at the bus's period on a SCHED_FIFO thread; returns the loop's stats.
  rt::StatsSummary run(std::uint64_t cycles);

  double amplitude_rad = 0.3;
  double frequency_hz = 1.0;
  bool enable = true;
  EventLog events;
  const std::vector<CycleRecord>& records() const noexcept { return records_; }
  std::size_t cycles_run() const noexcept { return n_; }
  /// First cycle at which `pred` holds, or −1.
  template <class F>
  long first(F pred) const {
    for (std::size_t k = 0; k < n_; ++k) {
      if (pred(records_[k])) return static_cast<long>(k);
    }
    return -1;
  }
  rt::CycleStats stats;

 private:
  drivers::ethercat::EthercatBus& bus_;
  rt::SteeredClock& clock_;
  drivers::ProcessImage image_{};
  std::vector<CycleRecord> records_;
  std::size_t n_ = 0;
  std::uint64_t stop_at_ = 0;
  bool group_stop_ = false;
  long enabled_at_ = -1;
  rt::Nanos t_enabled_ = 0;
  std::array<double, drivers::kMaxAxes> q0_{};
};

/// The build's bin directory (where the test binary and motion-ecat-sim live).
std::string bin_dir();

}  // namespace motion::netns
