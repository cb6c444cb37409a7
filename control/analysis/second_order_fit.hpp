#pragma once

#include <cstddef>

namespace motion::control {

/// Unit step response of ωn² / (s² + 2ζωn s + ωn²) at time t ≥ 0 (under-, critically and
/// over-damped). Pure function.
double second_order_step(double t_s, double natural_frequency_rad_s, double damping_ratio) noexcept;

/// A second-order step response fitted to samples.
struct SecondOrderFit {
  double natural_frequency_rad_s = 0.0;
  double damping_ratio = 0.0;
  double gain = 0.0;          ///< final value of the response per unit of the fitted step
  double rms_residual = 0.0;  ///< in the samples' unit
  bool converged = false;
};

/// Least-squares fit of y(t) ≈ gain · second_order_step(t, ωn, ζ) to `count` samples (t from
/// the step instant, y from the pre-step value) by Levenberg–Marquardt on (ωn, ζ, gain). The
/// start is taken from the data (overshoot and peak time, or the 63 % time when there is no
/// overshoot), never from what the response is expected to be. Set-up/analysis code.
SecondOrderFit fit_second_order_step(const double* t_s, const double* y, std::size_t count);

}  // namespace motion::control
