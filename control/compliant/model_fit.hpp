#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/compliant/arx_model.hpp"
#include "control/compliant/least_squares.hpp"

namespace motion::control {

/// One test run's data: the command applied (p×N) and the response measured (m×N), sampled at
/// the interface period. Runs may differ in length.
struct IoRecord {
  Eigen::MatrixXd input;
  Eigen::MatrixXd output;
};

/// A fitted model, or the reason there is none (then `model` is empty). Set-up code.
struct ModelFit {
  FitStatus status = FitStatus::kShapeMismatch;
  double condition_number = 0.0;
  double max_condition = kDefaultMaxCondition;
  double rms_residual = 0.0;  ///< one-step prediction residual, output units
  Eigen::Index equations = 0;
  std::optional<ArxModel> model;
  std::string describe() const;
};

/// The robot level's FIR model (eq. 6 without A terms): least squares of
/// y(k+1) − S u(k) on u(k−i) − u(k), i = 1 … n_b, over every sample of every record that has
/// its whole history. Refuses (status kPoorlyExcited, no model) when the regressor's condition
/// number exceeds `max_condition`.
ModelFit fit_fir(const std::vector<IoRecord>& records, int nb, const Eigen::MatrixXd& selection,
                 double max_condition = kDefaultMaxCondition);

/// fit_fir() of each axis on its own (1×1 models from row i of the inputs to row i of the
/// outputs, p = m), as one model with diagonal B_i: the decoupled model a joint's own servo
/// loop has. Refused when any axis's fit is; the condition number is the worst axis's.
ModelFit fit_fir_per_axis(const std::vector<IoRecord>& records, int nb, double max_condition = kDefaultMaxCondition);

/// The end-effector level's IIR model (eq. 6 with A_0 … A_na, matrix coefficients): least
/// squares on u(k−i) − u(k) (i = 1 … n_b) and y(k−i) − S u(k) (i = 0 … n_a). Same refusal.
ModelFit fit_iir(const std::vector<IoRecord>& records, int na, int nb, const Eigen::MatrixXd& selection,
                 double max_condition = kDefaultMaxCondition);

}  // namespace motion::control
