#pragma once

#include <Eigen/Core>

#include "control/identification/base_parameters.hpp"

namespace motion::ident {

struct ConsistentFitOptions {
  /// Weight of the pull towards the prior, relative to the data's information: small, so it only
  /// decides what the data cannot (the parameters outside the base combinations).
  double prior_weight = 1e-6;
  int max_iterations = 300;
};

struct ConsistentParameters {
  Eigen::VectorXd pi;    ///< full π, physically consistent by construction
  Eigen::VectorXd base;  ///< its base parameters K π
  double mahalanobis = 0.0;  ///< √((Kπ − π̂_b)ᵀ H (Kπ − π̂_b)): how far from the estimate, in σ
  int iterations = 0;
};

/// The physically consistent π closest to a base-parameter estimate π̂_b in the estimate's own
/// metric (its information matrix H, so well-determined combinations are kept tightest), and
/// among those the closest to `prior` (the nominal model) in relative terms:
///   min (Kπ − π̂_b)ᵀ H (Kπ − π̂_b) + λ Σ_k ((π_k − prior_k)/s_k)².
/// π is parameterised so every iterate is consistent: each link's pseudo-inertia J = L Lᵀ with L
/// lower triangular and a positive (exponential) diagonal, so J ≻ 0 (mass > 0, inertia positive
/// definite, triangle inequality); Coulomb, viscous, Stribeck and armature terms as squares.
/// Solved by Levenberg–Marquardt on the QR of the augmented Jacobian. `prior` must be
/// consistent (it is the start); throws std::invalid_argument if it is not.
ConsistentParameters consistent_parameters(const ParameterLayout& layout, const BaseParameters& base,
                                           const Eigen::VectorXd& base_estimate, const Eigen::MatrixXd& information,
                                           const Eigen::VectorXd& prior, const ConsistentFitOptions& options = {});

}  // namespace motion::ident
