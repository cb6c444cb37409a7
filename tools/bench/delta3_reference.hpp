#pragma once

#include <Eigen/Dense>

#include "control/kinematics/delta3_geometry.hpp"
#include "control/models/delta3_inertia.hpp"

namespace motion::bench {

/// The delta-3 cycle done the plain way, for comparison: the IK by intersecting two circles in
/// each arm's plane, the FK by the two linear and one quadratic equation of the three spheres,
/// the Jacobian and J̇θ̇ by central differences of the FK (the report differentiated its FK),
/// and τ = M θ̈ + m_P Jᵀ J̇θ̇ + g with M = I_a + m_P JᵀJ, all in heap-sized Eigen matrices.
/// Results agree with the closed forms to the differences' accuracy. Not RT-safe.
class PlainDelta3 {
 public:
  PlainDelta3(const control::Delta3Geometry& geometry, const control::Delta3Inertia& inertia);

  /// Elbow-out angle of arm i for platform position p; false out of reach.
  bool arm_ik(int arm, const Eigen::Vector3d& p, double& theta) const;
  bool ik(const Eigen::VectorXd& p, Eigen::VectorXd& theta) const;
  bool fk(const Eigen::VectorXd& theta, Eigen::VectorXd& p) const;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& theta) const;
  /// One control cycle: (p, ṗ, p̈) desired → θ, θ̇, θ̈ → τ. False if any step fails.
  bool cycle(const Eigen::VectorXd& p, const Eigen::VectorXd& pd, const Eigen::VectorXd& pdd, Eigen::VectorXd& theta,
             Eigen::VectorXd& tau) const;

 private:
  control::Delta3Geometry g_;
  control::Delta3Inertia m_;
};

}  // namespace motion::bench
