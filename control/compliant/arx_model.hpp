#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace motion::control {

/// The model structure of the adaptive feedforward (the reference scheme's eq. 6), written about the
/// moving working point u(k):
///   y(k+1) = S u(k) + Σ_{i=1..n_b} B_i (u(k−i) − u(k)) + Σ_{i=0..n_a} A_i (y(k−i) − S u(k)),
/// u ∈ ℝᵖ the command, y ∈ ℝᵐ the response, S (m×p) the map of a command into output
/// coordinates (I when they are the same). With no A terms it is an FIR model (the robot level,
/// the impulse response over n_b samples); with them an IIR model (the end-effector level,
/// n_a ≈ n_b ≈ the order of the poorly damped mount). The form fixes the static gain at one:
/// at rest y = S u. (The i = 0 term of the B sum, B_0 (u(k) − u(k)), vanishes, so B starts at 1.)
/// Set-up code: signals are column sequences (one column per sample), and it allocates.
struct ArxModel {
  Eigen::MatrixXd selection;          ///< S, m×p
  std::vector<Eigen::MatrixXd> b;     ///< B_1 … B_nb, each m×p
  std::vector<Eigen::MatrixXd> a;     ///< A_0 … A_na, each m×m; empty for an FIR model

  Eigen::Index inputs() const { return selection.cols(); }
  Eigen::Index outputs() const { return selection.rows(); }
  int nb() const { return static_cast<int>(b.size()); }
  /// n_a, or −1 for an FIR model (no A terms at all).
  int na() const { return static_cast<int>(a.size()) - 1; }

  /// The response to `u` (p×N) from rest: u(k) = u(0) for k < 0 and y(k) = S u(0) for k ≤ 0.
  /// Returns m×N. Throws std::invalid_argument when `u` has the wrong number of rows.
  Eigen::MatrixXd simulate(const Eigen::MatrixXd& u) const;

  /// G(e^{jωT}) at `f_hz` for sample period `period_s` (m×p): from the absolute form
  /// (zI − Σ A_i z⁻ⁱ) Y = (C₀ + Σ B_i z⁻ⁱ) U, C₀ = S − Σ A_i S − Σ B_i.
  Eigen::MatrixXcd frequency_response(double f_hz, double period_s) const;
};

}  // namespace motion::control
