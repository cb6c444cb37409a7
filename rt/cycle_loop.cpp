#include "rt/cycle_loop.hpp"

namespace motion::rt {

CycleLoop::CycleLoop(Clock& clock, const LoopConfig& config, CycleTask& task)
    : clock_(clock), config_(config), task_(task), full_stats_(std::make_unique<LatestValue<CycleStats>>()) {}

void CycleLoop::run() noexcept {
  running_.store(true, std::memory_order_release);
  const Nanos period = config_.period_ns;
  // t0 sits on the period grid, at least one period ahead, so the first wake is never late.
  const Nanos t0 = (clock_.now() / period + 2) * period;
  std::uint64_t k = 0;
  std::uint32_t consecutive = 0;
  Nanos late = 0;
  bool limit_reported = false;

  while (!stop_.load(std::memory_order_relaxed)) {
    CycleTiming timing;
    timing.cycle = k;
    timing.period_ns = period;
    timing.t_k = t0 + static_cast<Nanos>(k) * period;
    timing.planned_wake = timing.t_k - config_.shift_ns;
    clock_.sleep_until(timing.planned_wake);
    timing.actual_wake = clock_.now();
    const Nanos work_start = clock_.is_monotonic() ? timing.actual_wake : monotonic_now();
    timing.work_start = work_start;

    timing.consecutive_overruns = consecutive;
    timing.overrun_late_ns = consecutive > 0 ? late : 0;
    timing.overrun_limit = config_.overrun_limit;
    timing.overrun_limit_reached = consecutive >= config_.overrun_limit && config_.overrun_limit > 0;
    if (timing.overrun_limit_reached && limit_reported) {
      timing.overrun_limit_reached = false;  // reported once per streak; the task latches it
    }
    limit_reported = limit_reported || timing.overrun_limit_reached;
    timing.shutdown_requested =
        shutdown_.load(std::memory_order_relaxed) ||
        (config_.shutdown_after_cycles != 0 && stats_.cycles >= config_.shutdown_after_cycles);

    PhaseTimes phases;
    const bool keep_going = task_.run_cycle(timing, phases);

    const Nanos work_end = monotonic_now();
    if (phases.open_phase >= 0 && phases.open_phase < static_cast<int>(kPhaseCount)) {
      phases.ns[phases.open_phase] = work_end - phases.open_since;
    }
    const Nanos end = clock_.is_monotonic() ? work_end : clock_.now();
    stats_.wake_latency.record(timing.actual_wake - timing.planned_wake);
    stats_.compute.record(work_end - work_start);
    for (std::size_t i = 0; i < kPhaseCount; ++i) {
      stats_.phase[i].record(phases.ns[i]);
    }
    ++stats_.cycles;
    counter_.store(stats_.cycles, std::memory_order_relaxed);

    ++k;
    const Nanos next_wake = t0 + static_cast<Nanos>(k) * period - config_.shift_ns;
    if (end > next_wake) {
      late = end - next_wake;
      ++stats_.overruns;
      ++consecutive;
      if (consecutive > stats_.max_consecutive_overruns) {
        stats_.max_consecutive_overruns = consecutive;
      }
      // Whole periods already gone are skipped so the loop returns to the grid instead of
      // running a burst of late cycles; t_k stays t0 + k·T for every cycle that runs.
      const auto missed = static_cast<std::uint64_t>((end - next_wake) / period);
      k += missed;
      stats_.skipped_cycles += missed;
    } else {
      consecutive = 0;
      limit_reported = false;
    }

    if (stats_.cycles % config_.stats_publish_every == 0 || !keep_going) {
      summaries_.publish(summarize(stats_));
    }
    if (stats_.cycles % config_.full_stats_every == 0) {
      full_stats_->publish(stats_);
    }
    if (!keep_going) {
      break;
    }
  }
  summaries_.publish(summarize(stats_));
  running_.store(false, std::memory_order_relaxed);
  finished_.store(true, std::memory_order_release);
}

}  // namespace motion::rt
