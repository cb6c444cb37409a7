#pragma once

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/models/delta3_inertia.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// The delta-3's dynamics with every moving mass (model (b)), combined by virtual work.
/// The arms: rigid links about their shoulder axes, each with its share of the forearm at the
/// elbow, I_a = I_u + s m_f L_u², first moment h_a = m_u r_u + s m_f L_u. The platform: one
/// point mass m_P (platform, payload and the forearms' remaining shares) at p = FK(θ), with
/// ṗ = J θ̇ and p̈ = J θ̈ + J̇ θ̇ (control/kinematics/delta3_kinematics.hpp). The work of the
/// platform's inertial and weight force F = m_P (p̈ + g e_z) enters the joints as Jᵀ F:
///   τ = I_a θ̈ + h_a g cos θ + Jᵀ m_P (J θ̈ + J̇ θ̇ + g e_z),
/// so M = I_a 1 + m_P JᵀJ, C = m_P Jᵀ J̇ (Ṁ − 2C = m_P (J̇ᵀJ − JᵀJ̇), skew), g = h_a g cos θ +
/// m_P g Jᵀ e_z, and E = ½ θ̇ᵀ M θ̇ + h_a g Σ sin θᵢ + m_P g p_z.
/// Where the kinematics fails (unassemblable or parallel-singular θ) the outputs are NaN, so a
/// law reports kNonFinite and the cycle faults rather than acting on a wrong model.
/// Allocation-free and RT-safe after construction; one instance per thread.
class Delta3RigidModel final : public DynamicsModel {
 public:
  /// Throws std::invalid_argument for an impossible geometry or mass properties.
  Delta3RigidModel(const Delta3Geometry& geometry, const Delta3Inertia& inertia);

  Eigen::Index dof() const noexcept override { return 3; }
  void mass_matrix(const JointVector& q, JointMatrix& m) noexcept override;
  void coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept override;
  void gravity(const JointVector& q, JointVector& g) noexcept override;
  void inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                        JointVector& tau) noexcept override;
  double energy(const JointVector& q, const JointVector& qd) noexcept override;

  /// The same τ from a platform position already known to match θ (p = FK(θ)), as a cycle
  /// that has just solved the IK has it: no forward kinematics. RT-safe.
  KinematicsStatus inverse_dynamics_at(const Vec3& p, const Vec3& theta, const Vec3& theta_dot, const Vec3& theta_ddot,
                                       Vec3& tau) const noexcept;

  /// τ for a desired platform motion already mapped to the joints (Delta3Kinematics::
  /// inverse_motion), with the platform's acceleration p̈ known: F = m_P (p̈ + g e_z) enters as
  /// Jᵀ F = J_θ J_x⁻ᵀ F, one 3×3 solve, no J̇. RT-safe.
  KinematicsStatus inverse_dynamics_task(const Delta3Motion& motion, const Vec3& p_ddot, Vec3& tau) const noexcept;

  const Delta3Kinematics& kinematics() const noexcept { return kin_; }
  const Delta3Inertia& inertia() const noexcept { return inertia_; }
  /// Status of the last call's kinematics (kOk unless the outputs are NaN).
  KinematicsStatus last_status() const noexcept { return status_; }

 private:
  /// FK and the velocity maps at (θ, θ̇); false (and outputs to be NaN) on failure.
  bool evaluate(const JointVector& q, const Vec3& theta_dot) noexcept;

  Delta3Kinematics kin_;
  Delta3Inertia inertia_;
  double arm_inertia_, arm_moment_, platform_kg_;
  Vec3 p_;
  Delta3Maps maps_;
  KinematicsStatus status_ = KinematicsStatus::kOk;
};

}  // namespace motion::control
