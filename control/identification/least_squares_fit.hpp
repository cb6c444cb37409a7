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
  /// Where the samples carry the reference's states: instrumental variables, the base regressor
  /// on the reference as the instruments Z, π̂ = (Zᵀ W Y)⁻¹ Zᵀ W τ. In closed loop the torque
  /// answers the measurement's noise (the encoder's quantum through the gains), so the measured
  /// states' regressor and the torque share that noise and least squares is biased; the
  /// reference does not see it.
  bool instruments = true;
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
/// decomposition, never the normal equations. With instruments (FitOptions::instruments) both
/// passes are their instrumental-variable forms, and the covariance is the IV estimator's,
/// σ̂² (ZᵀWY)⁻¹ (ZᵀWZ) (YᵀWZ)⁻¹. Throws IdentificationError naming the condition
/// number when the samples are too few or too poorly excited to identify every base parameter.
BaseEstimate fit_base_parameters(ChainRegressor& regressor, const BaseParameters& base,
                                 const IdentificationSamples& samples, const FitOptions& options = {});

/// Y_b stacked over the samples (joint j of sample k in row k·n + j); of the reference's states
/// when `reference` (the instruments).
Eigen::MatrixXd stacked_base_regressor(ChainRegressor& regressor, const BaseParameters& base,
                                       const IdentificationSamples& samples, bool reference = false);

/// The condition number of `y` with its columns scaled to unit norm (infinite if a column is zero
/// or the matrix is rank deficient).
double scaled_condition_number(const Eigen::MatrixXd& y);

}  // namespace motion::ident
