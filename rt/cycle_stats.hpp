#pragma once

#include <cstdint>

#include "rt/histogram.hpp"

namespace motion::rt {

/// The phases of one cycle whose durations are kept apart.
enum class Phase : std::uint8_t { kReceive = 0, kControl = 1, kTransmit = 2 };
inline constexpr std::size_t kPhaseCount = 3;

/// What the loop measures, owned by the RT thread. Copy it out through a LatestValue.
struct CycleStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;              ///< cycles whose work ended after the next planned wake
  std::uint64_t max_consecutive_overruns = 0;
  std::uint64_t skipped_cycles = 0;        ///< whole periods lost to an overrun, re-aligned to the grid
  Histogram wake_latency{kNanosPerMicro};  ///< actual wake − planned wake (cyclictest's definition)
  Histogram compute{100};                  ///< wake → end of the cycle's work, 100 ns bins
  Histogram phase[kPhaseCount] = {Histogram{100}, Histogram{100}, Histogram{100}};
};

/// A compact summary for logs, status lines and telemetry: plain numbers, cheap to copy.
struct StatsSummary {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  std::uint64_t skipped_cycles = 0;
  Nanos wake_p50 = 0, wake_p99 = 0, wake_max = 0;
  Nanos compute_p50 = 0, compute_p99 = 0, compute_max = 0;
  Nanos phase_p99[kPhaseCount] = {0, 0, 0};
  Nanos phase_max[kPhaseCount] = {0, 0, 0};
};

/// Summarises. RT-safe (a walk over the fixed bins).
StatsSummary summarize(const CycleStats& stats) noexcept;

}  // namespace motion::rt
