#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "rt/clock.hpp"
#include "rt/cycle_stats.hpp"
#include "rt/latest_value.hpp"
#include "rt/time.hpp"

namespace motion::rt {

/// Timing of one cycle, distributed-clock style: t_k = t0 + k·T is the nominal SYNC instant
/// the cycle's outputs apply at; the loop wakes `shift` before it to compute them.
struct CycleTiming {
  std::uint64_t cycle = 0;      ///< k
  Nanos t_k = 0;                ///< nominal time of this cycle
  Nanos period_ns = 0;          ///< T
  Nanos planned_wake = 0;       ///< t_k − shift
  Nanos actual_wake = 0;        ///< when the thread really woke
  Nanos work_start = 0;         ///< CLOCK_MONOTONIC when the cycle's work began (phase times)
  std::uint32_t consecutive_overruns = 0;  ///< overruns in a row that ended just before this cycle
  Nanos overrun_late_ns = 0;               ///< with an overrun: how far the last cycle ended past its next wake
  std::uint32_t overrun_limit = 0;        ///< the configured K (0: overruns never stop the machine)
  bool overrun_limit_reached = false;      ///< the configured K in a row was reached
  bool shutdown_requested = false;         ///< a clean stop was asked for: ramp down, then finish
};

/// Per-phase durations a task reports back for its cycle (ns); zero for phases it skipped.
struct PhaseTimes {
  Nanos ns[kPhaseCount] = {0, 0, 0};
  /// A task may leave its last phase open: it names the phase and when it began, and the loop
  /// ends it with its own reading at the end of the work (one clock read fewer per cycle).
  int open_phase = -1;
  Nanos open_since = 0;
};

/// The work of a cycle, behind a seam so tests can drive the loop with a mock.
class CycleTask {
 public:
  virtual ~CycleTask() = default;
  /// One cycle. Return false when the task is finished (after a clean stop). RT-safe.
  virtual bool run_cycle(const CycleTiming& timing, PhaseTimes& phases) noexcept = 0;
};

struct LoopConfig {
  Nanos period_ns = kNanosPerMilli;  ///< T
  Nanos shift_ns = 0;                ///< wake this long before t_k
  std::uint32_t overrun_limit = 10;  ///< K overruns in a row → `overrun_limit_reached`
  std::uint64_t shutdown_after_cycles = 0;  ///< 0: run until asked; else ask for a clean stop then
  std::uint64_t stats_publish_every = 100;  ///< cycles between summaries for the non-RT side
  std::uint64_t full_stats_every = 1000;    ///< cycles between full copies (histograms) for telemetry
};

/// The fixed-rate executive. `run()` executes on the calling thread (make it the RT thread);
/// everything it touches is allocated by the constructor.
class CycleLoop {
 public:
  CycleLoop(Clock& clock, const LoopConfig& config, CycleTask& task);

  /// Runs cycles until the task finishes or `request_stop()`. RT-safe after entry.
  void run() noexcept;

  /// Asks the task for a clean stop (it ramps down, then returns false). Any thread.
  void request_shutdown() noexcept { shutdown_.store(true, std::memory_order_relaxed); }
  /// Ends the loop at the next cycle boundary without asking the task. Any thread.
  void request_stop() noexcept { stop_.store(true, std::memory_order_relaxed); }

  /// Cycles executed so far; the supervisor feeds the watchdog only while this advances. Any thread.
  std::uint64_t cycle_counter() const noexcept { return counter_.load(std::memory_order_relaxed); }
  bool running() const noexcept { return running_.load(std::memory_order_acquire); }
  /// True once `run()` has returned; its acquire makes `stats()` safe to read. Any thread.
  bool finished() const noexcept { return finished_.load(std::memory_order_acquire); }

  /// Non-RT reader of the periodic summaries.
  bool read_summary(StatsSummary& out) noexcept { return summaries_.read(out); }
  /// Non-RT reader of the periodic full copies, histograms included.
  bool read_full_stats(CycleStats& out) noexcept { return full_stats_->read(out); }
  /// Full statistics; read only after `run()` has returned.
  const CycleStats& stats() const noexcept { return stats_; }
  const LoopConfig& config() const noexcept { return config_; }

 private:
  Clock& clock_;
  LoopConfig config_;
  CycleTask& task_;
  CycleStats stats_;
  LatestValue<StatsSummary> summaries_;
  std::unique_ptr<LatestValue<CycleStats>> full_stats_;  // large: on the heap, allocated once
  // Flags and counters below are relaxed: each is a single value with no data published behind it,
  // except finished_, whose release on exit publishes stats_ to a reader that acquires it.
  std::atomic<bool> shutdown_{false};
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  std::atomic<bool> finished_{false};
  std::atomic<std::uint64_t> counter_{0};
};

}  // namespace motion::rt
