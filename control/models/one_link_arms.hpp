#pragma once

#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// One arm of the delta report's simplified model: a 1-R link, its own inertia and gravity,
/// nothing from the other arms or the platform.
struct OneLinkArm {
  double inertia_kgm2 = 0.0;    ///< I about the axis, > 0
  double mass_kg = 0.0;         ///< m ≥ 0
  double com_m = 0.0;           ///< r: axis to centre of mass
  double viscous_nm_s = 0.0;    ///< B ≥ 0, kept apart from M, C, g (see below)
};

/// The report's model (a): each arm an independent 1-R link,
///   τᵢ = Iᵢ θ̈ᵢ + Bᵢ θ̇ᵢ + mᵢ g rᵢ cos θᵢ,
/// with θ measured from the horizontal, positive up (the report writes sin for its angle from
/// the vertical). M = diag(I), C = 0, g(θ) = m g r cos θ; the viscous term B is friction, so it
/// stays out of the DynamicsModel (laws add it as friction feedforward, plants as friction).
class OneLinkArms final : public DynamicsModel {
 public:
  /// Throws std::invalid_argument for 0 or more than kMaxJoints arms, I ≤ 0, m < 0, B < 0,
  /// g < 0 or anything not finite.
  OneLinkArms(const OneLinkArm* arms, Eigen::Index count, double gravity_m_s2);

  Eigen::Index dof() const noexcept override { return n_; }
  void mass_matrix(const JointVector& q, JointMatrix& m) noexcept override;
  void coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept override;
  void gravity(const JointVector& q, JointVector& g) noexcept override;
  void inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                        JointVector& tau) noexcept override;
  double energy(const JointVector& q, const JointVector& qd) noexcept override;

  const OneLinkArm& arm(Eigen::Index i) const noexcept { return arms_[i]; }

 private:
  Eigen::Index n_;
  double gravity_;
  OneLinkArm arms_[kMaxJoints];
};

}  // namespace motion::control
