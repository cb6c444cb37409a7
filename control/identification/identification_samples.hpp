#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "control/identification/recording.hpp"

namespace motion::ident {

/// States and torques ready for the regression: q, q̇, q̈ and τ at the same instants.
struct IdentificationSamples {
  Eigen::MatrixXd q, qd, qdd, tau;  ///< rows × joints
  /// The reference's states at the same instants, filtered alike; empty when the recording has
  /// no reference.
  Eigen::MatrixXd q_ref, qd_ref, qdd_ref;
  std::vector<std::uint64_t> cycle;  ///< the recording's cycle of each row

  Eigen::Index rows() const noexcept { return q.rows(); }
};

struct SampleOptions {
  /// Zero-phase low-pass on positions and torques alike; 0 = cutoff_for(), derived from the rate.
  double cutoff_hz = 0.0;
  int decimation = 10;      ///< every k-th filtered sample enters the fit
};

/// The low-pass cutoff the samples use at `period_s`: the given one, else 0.4 / (period ·
/// decimation), 80 % of the Nyquist frequency of the decimated samples — as high as the filter
/// can go while what survives decimation does not alias. (Lower cutoffs bias the fit: the
/// regressor is nonlinear in q and q̇, so filtering does not commute with it, and the torque of a
/// stiff excitation loop has content well above the excitation's own harmonics.)
double cutoff_for(const SampleOptions& options, double period_s);

/// What preparing the samples found in the recording.
struct SampleReport {
  std::vector<std::uint64_t> nan_cycles;  ///< rows with a non-finite position or torque (never used)
  std::size_t disabled_rows = 0;          ///< rows where a drive was not enabled (not used)
  std::size_t segments = 0;               ///< runs of consecutive usable cycles long enough to filter
  std::size_t short_segments = 0;         ///< runs too short to filter (dropped)
  double cutoff_hz = 0.0;                 ///< the low-pass used (cutoff_for)
};

/// Velocities and accelerations by zero-phase filtering of the recorded positions and central
/// differences; the torques aligned to the position samples (TorqueTiming) and filtered with
/// the same filter, so both sides of τ = Y π see the same attenuation. Each run of consecutive,
/// enabled, finite cycles is filtered on its own (a NaN or a gap splits runs; it never enters
/// a filter), and its first and last settling times are dropped.
IdentificationSamples prepare_samples(const Recording& recording, const SampleOptions& options, SampleReport& report);

}  // namespace motion::ident
