#pragma once

#include <Eigen/Core>

#include "control/compliant/arx_model.hpp"

namespace motion::control {

/// How far a test run's command must change to remove its measured error, from the model
/// (the reference scheme's eq. 7): with e = target − measured (m×N) and Δ the change of the command
/// (p×N), for every k
///   C₀ Δ(k) + Σ_{i=1..n_b} B_i Δ(k−i) = e(k+1) − Σ_{i=0..n_a} A_i e(k−i),
///   C₀ = S − Σ A_i S − Σ B_i,
/// which is eq. 6 written for the optimal command and the target, minus eq. 6 for the
/// command and the measured run. Δ and e are zero before the run starts. The equations are
/// weighted by W and solved for Δ in the least-squares sense by the banded information filter
/// (the matrix is block lower-triangular with n_b sub-diagonals), with a prior that keeps the
/// commands no equation constrains (after the run's last response) unchanged.
struct CorrectionOptions {
  /// W on the m equations of each sample (m×m); empty means I.
  Eigen::MatrixXd weight;
  /// Prior information λ on every Δ: λ = σ_e² / σ_Δ², the equation noise over the spread a
  /// correction may have (both in output units), > 0.
  double prior_information = 1e-8;
};

struct Correction {
  bool ok = false;              ///< false: the information matrix was not positive definite
  Eigen::MatrixXd delta;        ///< Δ, p×N
  double equation_rms = 0.0;    ///< RMS of the equations' right-hand sides, (I − A) e
  double residual_rms = 0.0;    ///< RMS of what Δ leaves of them
};

/// Δ for the error `error` (m×N) of a run. Throws std::invalid_argument when `error` has the
/// wrong number of rows or the weight the wrong shape.
Correction correct_command(const ArxModel& model, const Eigen::MatrixXd& error, const CorrectionOptions& options);

}  // namespace motion::control
