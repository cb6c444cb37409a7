#pragma once

#include <Eigen/Core>

#include "control/identification/parameter_layout.hpp"
#include "control/models/chain_data.hpp"

namespace motion::ident {

/// The dynamics of a serial chain written linearly in its parameters,
///   τ = Y(q, q̇, q̈) π,
/// π as in ParameterLayout: per link (m, m·c, I about the link origin), per joint friction,
/// offset and armature. The rigid-body part is Newton–Euler about each link's origin, which is
/// linear in (m, m·c, I_O): link i's wrench from its own velocity ω, acceleration ω̇ and origin
/// acceleration a (gravity as a base acceleration) is
///   f = m a + (ω̇× + ω×ω×) h,   n = I_O ω̇ + ω × (I_O ω) − a × h,
/// carried back joint by joint and projected on each joint's axis. O(n²) per sample.
/// Set-up and offline code: it allocates nothing per call, but it is not on the RT path.
class ChainRegressor {
 public:
  /// Copies the chain (its kinematics and gravity are used; its inertias are not).
  ChainRegressor(const control::ChainModel& model, const ParameterLayout& layout);

  Eigen::Index dof() const noexcept { return model_.dof(); }
  Eigen::Index parameters() const noexcept { return layout_.size(); }
  const ParameterLayout& layout() const noexcept { return layout_; }
  const control::ChainModel& model() const noexcept { return model_; }

  /// Writes Y at one state into `y` (dof × parameters, overwritten).
  void compute(const control::JointVector& q, const control::JointVector& qd, const control::JointVector& qdd,
               Eigen::Ref<Eigen::MatrixXd> y);

 private:
  using LinkBlock = Eigen::Matrix<double, 6, kInertialPerLink>;  // rows: force (3), moment (3)

  control::ChainModel model_;
  ParameterLayout layout_;
  control::ChainData data_;
};

}  // namespace motion::ident
