#pragma once

#include <Eigen/Eigenvalues>

#include "control/kinematics/kinematics.hpp"

namespace motion::control {

/// The task stiffness and damping an impedance without inertia shaping can hold at one pose.
/// There the tool's dynamics are Λ x̃̈ + B x̃̇ + K x̃ = F_ext with the arm's own Λ(q), whose modes
/// run at ω² = eig(Λ⁻¹K) and decay at β = eig(Λ⁻¹B); on a light wrist these can be far beyond
/// what a sampled loop holds (ω·T, β·T near 1 diverge). Each is computed as the eigenvalues of
/// the symmetric K^½ Λ⁻¹ K^½ (and B^½ Λ⁻¹ B^½), and only the modes beyond the bound are
/// softened: with A = W D Wᵀ, K_eff = K^½ W min(1, Ω²/D) Wᵀ K^½ has eig(Λ⁻¹K_eff) = min(D, Ω²),
/// likewise B_eff with Ω. When nothing exceeds the bound K_eff = K and B_eff = B exactly.
/// The result is continuous in Λ, so a moving arm changes it smoothly. RT-safe, allocation-free.
class SampledGainLimit {
 public:
  explicit SampledGainLimit(Eigen::Index task_dim);

  /// `stiffness` and `damping` are the diagonals of K and B (> 0), `lambda_inverse` is
  /// J M⁻¹ Jᵀ, `rate_bound_rad_s` is Ω = ρT_max / T.
  void compute(const TaskVector& stiffness, const TaskVector& damping, const TaskMatrix& lambda_inverse,
               double rate_bound_rad_s) noexcept;

  const TaskMatrix& stiffness() const noexcept { return k_; }
  const TaskMatrix& damping() const noexcept { return b_; }
  bool limited() const noexcept { return limited_; }

 private:
  /// out = g^½ W min(1, bound/D) Wᵀ g^½ for A = g^½ Λ⁻¹ g^½; returns true if a mode was cut.
  bool limit(const TaskVector& gain, const TaskMatrix& lambda_inverse, double bound, TaskMatrix& out) noexcept;

  Eigen::Index m_;
  Eigen::SelfAdjointEigenSolver<TaskMatrix> eigen_;
  TaskMatrix a_, w_, k_, b_;
  TaskVector root_, cut_;
  bool limited_ = false;
};

}  // namespace motion::control
