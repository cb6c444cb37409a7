#pragma once

#include <Eigen/Dense>

#include "control/kinematics/delta3_geometry.hpp"
#include "control/models/delta3_inertia.hpp"

namespace motion::bench {

/// What one plain delta-3 cycle yields: the joint reference, the task Jacobian (ṗ = J θ̇) and
/// the feedforward torque.
struct PlainDelta3Cycle {
  Eigen::VectorXd theta, theta_dot, theta_ddot, tau;
  Eigen::MatrixXd jacobian;
};

/// The delta-3 cycle done the textbook way, as a peer for the benchmarks: the IK by
/// intersecting two circles in each arm's plane; the FK by the two planes and one quadratic of
/// the three spheres; J = J_x⁻¹ J_θ from the constraints |wᵢ|² = L_f² (wᵢ = platform joint −
/// elbow); J̇θ̇ = J_x⁻¹ cᵢ from their second derivative; θ̇ = J⁻¹ṗ, θ̈ = J⁻¹(p̈ − J̇θ̇); and
/// τ = M θ̈ + m_P Jᵀ J̇θ̇ + g with M = I_a + m_P JᵀJ — the same model as
/// control::Delta3RigidModel, written with general dynamic-size Eigen matrices and LU solves.
/// Not RT-safe (allocates).
class PlainDelta3 {
 public:
  PlainDelta3(const control::Delta3Geometry& geometry, const control::Delta3Inertia& inertia);

  /// Elbow-out angle of arm i for platform position p; false out of reach.
  bool arm_ik(int arm, const Eigen::Vector3d& p, double& theta) const;
  bool ik(const Eigen::VectorXd& p, Eigen::VectorXd& theta) const;
  bool fk(const Eigen::VectorXd& theta, Eigen::VectorXd& p) const;
  /// One control cycle: (p, ṗ, p̈) desired → θ, J, θ̇, θ̈ → τ. False if the IK fails.
  bool cycle(const Eigen::VectorXd& p, const Eigen::VectorXd& pd, const Eigen::VectorXd& pdd,
             PlainDelta3Cycle& out) const;

 private:
  control::Delta3Geometry g_;
  control::Delta3Inertia m_;
};

}  // namespace motion::bench
