#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "control/kinematics/kinematics.hpp"

namespace motion::control {

/// dof × task matrices (the dynamically consistent inverse J̄).
using JointTaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxTaskDim>;

/// The robot's inertia as the task sees it, at one pose:
///   Λ = (J M⁻¹ Jᵀ)⁻¹,  J̄ = M⁻¹ Jᵀ Λ (dynamically consistent inverse),  N = I − J̄ J,
/// so that a joint acceleration J̄ a + N q̈₀ gives the task acceleration a exactly (J J̄ = I,
/// J N = 0) and a torque Nᵀ τ₀ never accelerates the tool.
///
/// Singularity damping: Λ⁻¹ is decomposed (rotation rows scaled by a length L so every
/// eigenvalue is an inverse mass, 1/kg); a direction whose apparent mass 1/s exceeds m_max
/// keeps Λ's eigenvalue s/ε² (ε = 1/m_max) instead of 1/s, continuous at s = ε and zero at
/// the singularity. There J J̄ ≠ I along the damped directions: the task gives way rather
/// than asking for unbounded torque.
class TaskInertia {
 public:
  /// `max_apparent_mass_kg` may be +inf (no damping). Set-up code.
  TaskInertia(Eigen::Index task_dim, Eigen::Index dof, double max_apparent_mass_kg, double characteristic_length_m);

  /// Computes Λ, J̄ and N from M(q) and J(q). Returns false when M is not positive definite
  /// (the outputs are then unspecified). RT-safe, allocation-free.
  bool compute(const JointMatrix& mass, const TaskJacobian& j) noexcept;

  const TaskMatrix& lambda() const noexcept { return lambda_; }
  const JointTaskMatrix& jbar() const noexcept { return jbar_; }
  const JointMatrix& nullspace() const noexcept { return null_; }
  /// √(s_min/s_max) of the scaled Λ⁻¹: 1 isotropic, 0 singular.
  double inverse_condition() const noexcept { return inverse_condition_; }
  /// Λ⁻¹ = J M⁻¹ Jᵀ as computed (undamped, unscaled).
  const TaskMatrix& lambda_inverse() const noexcept { return lambda_inverse_; }
  /// True when the last compute() damped at least one direction.
  bool damped() const noexcept { return damped_; }
  /// x = M⁻¹ b with the last factorisation. RT-safe.
  void solve_mass(const JointVector& b, JointVector& x) const noexcept { x = llt_.solve(b); }

 private:
  Eigen::Index m_, n_;
  double epsilon_;  ///< 1/m_max, 0 without damping
  double length_;
  Eigen::LLT<JointMatrix> llt_;
  Eigen::SelfAdjointEigenSolver<TaskMatrix> eigen_;
  JointTaskMatrix minv_jt_, jbar_;
  TaskMatrix inverse_, lambda_, vectors_;
  TaskMatrix lambda_inverse_;
  TaskVector scale_, inverse_values_;
  JointMatrix null_;
  double inverse_condition_ = 0.0;
  bool damped_ = false;
};

}  // namespace motion::control
