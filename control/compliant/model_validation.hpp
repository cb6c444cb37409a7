#pragma once

#include <vector>

#include <Eigen/Core>

#include "control/compliant/arx_model.hpp"

namespace motion::control {

/// A periodic multisine for measuring a frequency response: components at multiples of
/// 1 / record_s, each of amplitude min(amplitude, acceleration / (2πf)²), Schroeder phases so
/// the sum's crest stays low. Validation data for a model identified elsewhere.
struct Multisine {
  double record_s = 2.0;               ///< one period; the frequency resolution is 1/record_s
  std::vector<double> frequencies_hz;  ///< each a multiple of 1/record_s
  double amplitude_m = 3e-4;
  double acceleration_m_s2 = 1.0;
};

/// The study's default: every bin from 0.5 to 25 Hz, every 2 Hz from 26 Hz to 0.8 × Nyquist.
Multisine default_multisine(double period_s);

/// `periods` + 1 periods on one axis (the first is the transient, not analysed), axes×N offsets.
Eigen::MatrixXd multisine_signal(const Multisine& ms, int axis, int periods, double period_s, int axes = 3);

/// The response (m×p per frequency) from p runs, one per input axis (m the outputs' rows):
/// the DFT of the output over the analysed periods divided by the input's at each component.
std::vector<Eigen::MatrixXcd> measured_response(const Multisine& ms, const std::vector<Eigen::MatrixXd>& inputs,
                                                const std::vector<Eigen::MatrixXd>& outputs, int periods,
                                                double period_s);

/// ρ(f) = ‖I − Ĝ(f)⁻¹ G(f)‖₂ at each component: the part of a command a model-inverse update
/// gets wrong at f. The iteration u ← Q(u + Ĝ⁻¹ e) contracts at f when |Q(f)| ρ(f) < 1.
std::vector<double> relative_model_error(const ArxModel& model, const Multisine& ms,
                                         const std::vector<Eigen::MatrixXcd>& measured, double period_s);

/// The highest cutoff f_c (searched in steps of 1/record_s) of the zero-phase low-pass Q
/// (|Q| = 1 / (1 + (f/f_c)⁴)) for which every measured |Q(f)| ρ(f) ≤ `contraction`: the
/// learning then shrinks the error at every measured frequency by at least that factor.
/// 0 when even the lowest cutoff fails.
double learning_cutoff_hz(const Multisine& ms, const std::vector<double>& rho, double contraction);

/// The frequency (searched from f_min to f_max in steps of `step_hz`) at which the DFT of
/// `signal` (one row, its mean removed) peaks: the frequency an oscillation rings at.
double dominant_frequency_hz(const Eigen::RowVectorXd& signal, double period_s, double f_min_hz, double f_max_hz,
                             double step_hz = 0.1);

}  // namespace motion::control
