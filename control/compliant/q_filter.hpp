#pragma once

#include <Eigen/Core>

namespace motion::control {

/// The learning loop's robustness filter Q: a zero-phase low-pass (a second-order Butterworth
/// run forwards and backwards, so |Q| = 1 / (1 + (f/f_c)⁴) and no phase) over a whole
/// sequence (one row per signal), its ends extended by their first and last values. A learned
/// correction passes through Q so that it only acts where the model it came from is right: a
/// model-based iteration e ← (I − G Ĝ⁻¹) e shrinks the error at f only where
/// ‖I − G Ĝ⁻¹‖ < 1, and grows it elsewhere. Set-up code.
Eigen::MatrixXd zero_phase_lowpass(const Eigen::MatrixXd& x, double cutoff_hz, double period_s);

/// Q as the learning loop uses it: cutoff 0 passes everything.
struct QFilter {
  double cutoff_hz = 0.0;
  double period_s = 0.0;
  Eigen::MatrixXd apply(const Eigen::MatrixXd& x) const {
    return cutoff_hz > 0.0 ? zero_phase_lowpass(x, cutoff_hz, period_s) : x;
  }
};

}  // namespace motion::control
