#pragma once

#include <Eigen/Core>

#include "control/identification/base_parameters.hpp"

namespace motion::ident {

struct ConsistentFitOptions {
  /// Weight of the pull towards the prior, relative to the data's information: small, so it only
  /// decides what the data cannot (the parameters outside the base combinations).
  double prior_weight = 1e-6;
  /// Newton steps at most, over all barrier stages.
  int max_iterations = 2000;
  /// The barrier method's duality gap at the end, in the objective's units (squared standard
  /// deviations of the estimate): the returned f is within this of the constrained minimum.
  double tolerance = 1e-9;
};

struct ConsistentParameters {
  Eigen::VectorXd pi;    ///< full π, physically consistent by construction
  Eigen::VectorXd base;  ///< its base parameters K π
  double mahalanobis = 0.0;  ///< √((Kπ − π̂_b)ᵀ H (Kπ − π̂_b)): how far from the estimate, in σ
  int iterations = 0;    ///< Newton steps taken
};

/// The physically consistent π closest to a base-parameter estimate π̂_b in the estimate's own
/// metric (its information matrix H, so well-determined combinations are kept tightest), and
/// among those the closest to `prior` (the nominal model) in relative terms:
///   min (Kπ − π̂_b)ᵀ H (Kπ − π̂_b) + λ Σ_k ((π_k − prior_k)/s_k)².
/// subject to every link's pseudo-inertia J ≻ 0 (mass > 0, inertia positive definite, triangle
/// inequality) and every Coulomb, viscous, Stribeck and armature term > 0. The problem is convex
/// (a quadratic over linear matrix inequalities), so its minimum is global; it is solved by the
/// barrier method (−log det J per link, −log of each positive term) with damped Newton steps,
/// every iterate strictly inside the consistent set. `prior` must have consistent links (it is
/// the start); throws std::invalid_argument if it has not.
ConsistentParameters consistent_parameters(const ParameterLayout& layout, const BaseParameters& base,
                                           const Eigen::VectorXd& base_estimate, const Eigen::MatrixXd& information,
                                           const Eigen::VectorXd& prior, const ConsistentFitOptions& options = {});

}  // namespace motion::ident
