#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/identification/chain_regressor.hpp"

namespace motion::ident {

/// The identifiable combinations of π. Some columns of Y are zero for every motion (a link's
/// inertia about axes it never turns about) and some are fixed combinations of others (a child's
/// mass acts like a first moment of its parent): only r = rank(Y) combinations
///   π_b = π_I + β π_D
/// of the independent parameters π_I with the dependent ones π_D can be identified, and
/// Y π = Y_I π_b exactly. Found numerically (see find_base_parameters), so it holds for any chain.
class BaseParameters {
 public:
  BaseParameters() = default;
  BaseParameters(Eigen::Index full_size, std::vector<Eigen::Index> independent, std::vector<Eigen::Index> dependent,
                 Eigen::MatrixXd beta);

  Eigen::Index size() const noexcept { return static_cast<Eigen::Index>(independent_.size()); }
  Eigen::Index full_size() const noexcept { return full_size_; }
  /// Indices into π of the parameters that stand for each base parameter.
  const std::vector<Eigen::Index>& independent() const noexcept { return independent_; }
  const std::vector<Eigen::Index>& dependent() const noexcept { return dependent_; }
  /// r × (p − r): dependent parameter l enters base parameter k with coefficient beta(k, l).
  const Eigen::MatrixXd& beta() const noexcept { return beta_; }

  /// K (r × p) with π_b = K π.
  const Eigen::MatrixXd& map() const noexcept { return map_; }
  Eigen::VectorXd from_full(const Eigen::VectorXd& pi) const { return map_ * pi; }
  /// Y_b: the independent columns of a full regressor (any number of rows).
  Eigen::MatrixXd select(const Eigen::MatrixXd& y_full) const;

  /// One line per base parameter: "b7 = Izz2 + 0.1823 m3 + 0.425 mx3", with the name of each
  /// parameter and 4 significant digits; then the parameters that no motion can identify.
  std::string regrouping(const ParameterLayout& layout) const;
  /// Name of base parameter k as its leading full parameter ("Izz2+").
  std::string name(const ParameterLayout& layout, Eigen::Index k) const;

 private:
  Eigen::Index full_size_ = 0;
  std::vector<Eigen::Index> independent_;
  std::vector<Eigen::Index> dependent_;
  Eigen::MatrixXd beta_;
  Eigen::MatrixXd map_;
};

struct BaseParameterOptions {
  std::uint64_t seed = 1;
  int samples = 200;                ///< random states stacked
  double position_range_rad = 3.14159;  ///< q uniform in ±range (m for prismatic joints: a tenth)
  double velocity_range_rad_s = 2.0;
  double acceleration_range_rad_s2 = 5.0;
  double rank_tolerance = 1e-8;     ///< relative to the largest |R_kk| of the column-scaled QR
};

/// Base parameters of `regressor`'s chain by a QR decomposition with column pivoting of Y
/// stacked over random states, its columns first scaled to unit norm so the pivoting does not
/// depend on units: Y_s P = Q [R₁ R₂], rank r from R's diagonal, and β = R₁⁻¹R₂ rescaled.
/// Deterministic for a seed.
BaseParameters find_base_parameters(ChainRegressor& regressor, const BaseParameterOptions& options = {});

}  // namespace motion::ident
