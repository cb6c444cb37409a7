#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "daemon/cycle/axis_group.hpp"
#include "daemon/cycle/cycle_sample.hpp"
#include "daemon/cycle/event_queue.hpp"
#include "daemon/cycle/flight_recorder.hpp"
#include "daemon/cycle/group_command.hpp"
#include "drivers/bus.hpp"
#include "rt/bus_diagnostics.hpp"
#include "rt/capacities.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/latest_value.hpp"
#include "rt/spsc_queue.hpp"

namespace motion::daemon {

using CommandQueue = rt::SpscQueue<GroupCommand, rt::kCommandQueueDepth>;
using SampleQueue = rt::SpscQueue<CycleSample, rt::kSampleQueueDepth>;

/// The work of one cycle (docs/design.md): receive from every bus, drain commands, run every group
/// (safety, trajectory at t_k, law, limits), transmit to every bus, push one sample per group.
/// Everything is built and bound before activation; `run_cycle` only walks fixed arrays.
class MotionCycle final : public rt::CycleTask {
 public:
  static constexpr std::size_t kMaxCommandsPerCycle = rt::kCommandsPerCycle;

  MotionCycle(std::vector<std::unique_ptr<drivers::Bus>> buses, std::vector<std::unique_ptr<AxisGroup>> groups);

  /// Set-up: opens every bus (throws if one cannot start, before anything is enabled).
  void activate();
  void deactivate() noexcept;

  bool run_cycle(const rt::CycleTiming& timing, rt::PhaseTimes& phases) noexcept override;

  drivers::ProcessImage& image(std::size_t bus) noexcept { return images_[bus]; }
  std::size_t bus_count() const noexcept { return buses_.size(); }
  drivers::Bus& bus(std::size_t i) noexcept { return *buses_[i]; }
  std::size_t group_count() const noexcept { return groups_.size(); }
  AxisGroup& group(std::size_t i) noexcept { return *groups_[i]; }
  const AxisGroup& group(std::size_t i) const noexcept { return *groups_[i]; }

  EventQueue& events() noexcept { return events_; }
  /// Commands from the daemon's main thread (signals, e-stop input): its one producer.
  CommandQueue& commands() noexcept { return *commands_; }
  /// Commands from the network side (DDS command server's worker thread): its one producer.
  CommandQueue& remote_commands() noexcept { return *remote_commands_; }
  SampleQueue& samples() noexcept { return *samples_; }

  /// Cycles so far with no overrun and every bus reporting kOk (readiness for READY=1). Any thread.
  std::uint64_t clean_cycles() const noexcept { return clean_cycles_.load(std::memory_order_relaxed); }
  /// Every bus reported kOk in the last cycle. Any thread.
  bool buses_ok() const noexcept { return buses_ok_.load(std::memory_order_relaxed); }
  /// Every group's sample of every cycle also goes here (optional; set before activation).
  void set_recorder(FlightRecorder* recorder) noexcept { recorder_ = recorder; }
  /// Every `cycles` cycles (and in the first) each bus's diagnostics are copied out, as the loop
  /// copies its statistics (rt::LoopConfig::full_stats_every). Set before activation.
  void set_diagnostics_every(std::uint64_t cycles) noexcept { diagnostics_every_ = cycles > 0 ? cycles : 1; }
  /// Non-RT reader of bus `i`'s newest diagnostics copy; false (and `out` as it was) when none is
  /// new since the last read.
  bool read_diagnostics(std::size_t i, rt::BusDiagnostics& out) noexcept { return diagnostics_[i]->read(out); }

 private:
  std::vector<std::unique_ptr<drivers::Bus>> buses_;
  std::vector<drivers::ProcessImage> images_;
  std::vector<std::unique_ptr<AxisGroup>> groups_;
  EventQueue events_;
  std::unique_ptr<CommandQueue> commands_;
  std::unique_ptr<CommandQueue> remote_commands_;
  std::unique_ptr<SampleQueue> samples_;
  bool shutdown_sent_ = false;
  CycleSample sample_;
  FlightRecorder* recorder_ = nullptr;
  /// One triple buffer per bus, RT → non-RT (large: the phase-error histogram; allocated once).
  std::vector<std::unique_ptr<rt::LatestValue<rt::BusDiagnostics>>> diagnostics_;
  std::uint64_t diagnostics_every_ = 1000;
  std::uint64_t diagnostics_due_ = 0;  ///< cycles until the next copy
  std::atomic<std::uint64_t> clean_cycles_{0};  ///< relaxed: a counter, nothing published behind it
  std::atomic<bool> buses_ok_{false};           ///< relaxed: a flag, nothing published behind it
};

}  // namespace motion::daemon
