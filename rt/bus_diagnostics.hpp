#pragma once

#include <array>
#include <cstdint>

#include "rt/capacities.hpp"
#include "rt/signed_histogram.hpp"

namespace motion::rt {

/// What one bus reports about its link, the same block for every backend: each fills what applies
/// and leaves the rest zero (a simulated bus reports nothing, `reported` false). Filled by the
/// bus in the RT cycle and handed to the non-RT side by copy through an rt::LatestValue, like
/// CycleStats. Counters are cumulative since activation.
struct BusDiagnostics {
  bool reported = false;             ///< the bus keeps these figures at all
  std::uint64_t frames_sent = 0;     ///< cyclic frames handed to the wire
  std::uint64_t frames_received = 0; ///< cyclic frames (CAN: PDOs) that came back or arrived
  std::uint64_t frames_lost = 0;     ///< cyclic frames that never came back
  std::uint64_t bad_frames = 0;      ///< frames dropped as malformed or foreign
  std::uint64_t wkc_errors = 0;      ///< cyclic frames with a wrong working counter (EtherCAT)
  std::uint32_t max_lost_in_row = 0;
  /// Times the distributed-clock lock was lost in operation (|phase error| reached the bus's lock
  /// threshold after it had locked) and had to pull in again.
  std::uint64_t dc_lock_restarts = 0;
  std::uint8_t slave_count = 0;
  /// Per slave, position order: EtherCAT AL status (0x0130) and AL status code (0x0134).
  std::array<std::uint16_t, kMaxAxes> slave_state{}, slave_state_code{};
  /// Distributed clocks: the phase error ε = slaves' system time − our t_k time base, measured from
  /// each cycle's frame, in operation (from OP on). Signed: positive when SYNC0 is ahead of t_k.
  bool dc = false;
  double dc_rate_ppm = 0.0;  ///< the lock's rate: our time base against CLOCK_MONOTONIC
  double dc_last_ns = 0.0;   ///< the latest sample
  SignedHistogram dc_phase_error;  ///< a copy of the bus's own, its bin width included
};

}  // namespace motion::rt
