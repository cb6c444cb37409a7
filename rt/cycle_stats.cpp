#include "rt/cycle_stats.hpp"

namespace motion::rt {

StatsSummary summarize(const CycleStats& stats) noexcept {
  StatsSummary s;
  s.cycles = stats.cycles;
  s.overruns = stats.overruns;
  s.skipped_cycles = stats.skipped_cycles;
  s.wake_p50 = stats.wake_latency.percentile(0.50);
  s.wake_p99 = stats.wake_latency.percentile(0.99);
  s.wake_max = stats.wake_latency.max();
  s.compute_p50 = stats.compute.percentile(0.50);
  s.compute_p99 = stats.compute.percentile(0.99);
  s.compute_max = stats.compute.max();
  for (std::size_t i = 0; i < kPhaseCount; ++i) {
    s.phase_p99[i] = stats.phase[i].percentile(0.99);
    s.phase_max[i] = stats.phase[i].max();
  }
  return s;
}

}  // namespace motion::rt
