#pragma once

#include <Eigen/Core>

#include "control/identification/base_parameters.hpp"
#include "control/identification/identification_samples.hpp"

namespace motion::ident {

struct FitOptions {
  double max_condition = 1e3;   ///< refuse data whose column-scaled base regressor is worse
  int min_rows_per_parameter = 20;  ///< refuse fewer stacked equations than this per base parameter
  /// A joint's equation is left out where its speed is below this: around a reversal the
  /// filtered Coulomb term (a step) and the Coulomb term of the filtered speed differ.
  double min_speed_rad_s = 0.1;
};

/// The base parameters estimated from samples by weighted least squares.
struct BaseEstimate {
  Eigen::VectorXd base;            ///< π̂_b
  Eigen::MatrixXd covariance;      ///< of π̂_b: σ̂² (Y_bᵀ W Y_b)⁻¹ with W = diag(1/σ_j²)
  Eigen::MatrixXd information;     ///< its inverse
  control::JointVector sigma_nm;   ///< each joint's residual standard deviation (its weight 1/σ_j²)
  double condition_number = 0.0;   ///< of the column-scaled base regressor
  Eigen::Index equations = 0;
};

/// Two passes: ordinary least squares gives each joint's residual σ_j, then weighted least
/// squares with rows scaled by 1/σ_j (joints with noisier torque count less), both by a QR
/// decomposition, never the normal equations. Throws IdentificationError naming the condition
/// number when the samples are too few or too poorly excited to identify every base parameter.
BaseEstimate fit_base_parameters(ChainRegressor& regressor, const BaseParameters& base,
                                 const IdentificationSamples& samples, const FitOptions& options = {});

/// Y_b stacked over the samples (joint j of sample k in row k·n + j).
Eigen::MatrixXd stacked_base_regressor(ChainRegressor& regressor, const BaseParameters& base,
                                       const IdentificationSamples& samples);

/// The condition number of `y` with its columns scaled to unit norm (infinite if a column is zero
/// or the matrix is rank deficient).
double scaled_condition_number(const Eigen::MatrixXd& y);

}  // namespace motion::ident
