#pragma once

#include <cstdint>

#include "rt/signed_histogram.hpp"
#include "rt/steered_clock.hpp"
#include "rt/time.hpp"

namespace motion::drivers::ethercat {

/// Gains of the master's lock to the reference clock, from a second-order loop: ωn = 2π·natural_hz,
/// Kp = 2ζωn, Ki = ωn². A type-2 loop: a constant frequency offset (crystal drift) leaves no
/// steady phase error.
/// ωn is small against the cycle rate: the samples carry the send path's jitter (µs on a loaded
/// machine without hardware stamps), and a second-order loop passes noise of bandwidth
/// B = ωn(ζ + 1/(4ζ))/2, i.e. σ_out ≈ σ_in·√(2·B·T): 0.5 Hz at 1 kHz keeps 6 % of it.
struct DcLockParams {
  double natural_hz = 0.5;
  double damping = 1.0;
  /// A sample further than this from zero is used clamped to it: one frame held up in a busy
  /// kernel must not throw the time base off.
  rt::Nanos clamp_ns = 10 * rt::kNanosPerMicro;
};

/// Locks the master's time base to the reference clock's system time. Each cycle's frame reads
/// the reference clock (FRMW of 0x0910) as it passes; with the master time at which it was sent
/// that gives the phase error ε = system time − master time, which is the offset between the
/// cycle's t_k and the slaves' SYNC0 (both run on system time). A PI on ε steers the rate of the
/// SteeredClock the loop sleeps on. Every sample also goes into the phase-error statistics.
/// Allocation-free: RT-safe; loop thread only.
class DcMasterLock {
 public:
  /// 20 ns: fine against the sub-µs phase a lock on kernel stamps holds; the 2048 bins then span
  /// ±20.48 µs, twice the clamp and the default lock threshold (beyond: counted, max exact).
  static constexpr rt::Nanos kPhaseErrorBinNs = 20;

  DcMasterLock() = default;
  explicit DcMasterLock(const DcLockParams& p) noexcept : p_(p) {}

  /// Starts the integrator at the rate estimated during set-up.
  void reset(double rate) noexcept;
  /// One sample. `clock` may be null (measure only, no steering). Returns ε in ns.
  double update(std::int64_t reference_ns, rt::Nanos master_ns, rt::Nanos mono_ns, rt::Nanos dt_ns,
                rt::SteeredClock* clock) noexcept;

  double last_error_ns() const noexcept { return last_; }
  double mean_error_ns() const noexcept { return n_ ? sum_ / static_cast<double>(n_) : 0.0; }
  double max_abs_error_ns() const noexcept { return max_abs_; }
  std::uint64_t samples() const noexcept { return n_; }
  /// ε, signed, in kPhaseErrorBinNs bins (rt::SignedHistogram: |ε| percentiles fold its two halves).
  const rt::SignedHistogram& histogram() const noexcept { return hist_; }
  double integrator_rate() const noexcept { return integ_; }
  /// Forgets the statistics (not the lock), e.g. once converged.
  void reset_statistics() noexcept;

 private:
  DcLockParams p_{};
  double integ_ = 0.0;
  double last_ = 0.0, sum_ = 0.0, max_abs_ = 0.0;
  std::uint64_t n_ = 0;
  rt::SignedHistogram hist_{kPhaseErrorBinNs};
};

}  // namespace motion::drivers::ethercat
