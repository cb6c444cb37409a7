#pragma once

#include "control/laws/regressor.hpp"
#include "control/models/two_link_arm.hpp"

namespace motion::control {

/// The full inertial-parameter regressor of the rigid 2-link arm (TwoLinkArm):
///   π = [a1 + Jm1, a2, a3, Jm2, (m1 d1 + (mr2 + m2) L1) g, m2 d2 g],
///   τ1 = π1 a1 + π2 a2 + π3 (c2 (2 a1 + a2) − s2 (q̇2 v1 + (q̇1 + q̇2) v2)) + π5 c1 + π6 c12,
///   τ2 = π2 (a1 + a2) + π3 (c2 a1 + s2 q̇1 v1) + π4 a2 + π6 c12,
/// where (a1, a2) here are the entries of the reference acceleration a; τ₀ = 0.
class TwoLinkRegressor final : public Regressor {
 public:
  explicit TwoLinkRegressor(const TwoLinkParams& nominal, bool include_rotors = true) noexcept;

  Eigen::Index dof() const noexcept override { return 2; }
  Eigen::Index parameters() const noexcept override { return 6; }
  void nominal(ParamVector& pi) const noexcept override;
  void compute(const JointVector& q, const JointVector& qd, const JointVector& v, const JointVector& a,
               RegressorMatrix& y, JointVector& tau_known) noexcept override;

  /// The parameter vector of a given arm (for tests and for reading adapted values).
  static void parameters_of(const TwoLinkParams& p, bool include_rotors, ParamVector& pi) noexcept;

 private:
  TwoLinkParams p_;
  bool rotors_;
};

}  // namespace motion::control
