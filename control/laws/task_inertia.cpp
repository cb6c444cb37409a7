#include "control/laws/task_inertia.hpp"

#include <cmath>

namespace motion::control {

TaskInertia::TaskInertia(Eigen::Index task_dim, Eigen::Index dof, double max_apparent_mass_kg,
                         double characteristic_length_m)
    : m_(task_dim),
      n_(dof),
      epsilon_(std::isinf(max_apparent_mass_kg) ? 0.0 : 1.0 / max_apparent_mass_kg),
      length_(characteristic_length_m),
      llt_(kMaxJoints),
      eigen_(kMaxTaskDim) {
  minv_jt_.setZero(n_, m_);
  jbar_.setZero(n_, m_);
  inverse_.setZero(m_, m_);
  lambda_.setZero(m_, m_);
  vectors_.setZero(m_, m_);
  scale_.setOnes(m_);
  if (m_ == 6) scale_.tail<3>().setConstant(length_);
  inverse_values_.setZero(m_);
  lambda_inverse_.setZero(m_, m_);
  null_.setIdentity(n_, n_);
  llt_.compute(JointMatrix::Identity(n_, n_));
}

bool TaskInertia::compute(const JointMatrix& mass, const TaskJacobian& j) noexcept {
  llt_.compute(mass);
  if (llt_.info() != Eigen::Success) return false;
  minv_jt_ = llt_.solve(j.transpose());
  // Λ⁻¹ in scaled rows S J (S = diag(1, 1, 1, L, L, L)): every eigenvalue an inverse mass.
  inverse_.noalias() = j * minv_jt_;
  lambda_inverse_ = 0.5 * (inverse_ + inverse_.transpose());
  inverse_ = scale_.asDiagonal() * lambda_inverse_ * scale_.asDiagonal();
  eigen_.compute(inverse_);
  const auto& s = eigen_.eigenvalues();
  const double largest = s[m_ - 1];
  // Without damping the exact inverse, floored a hair above zero so it stays finite.
  const double floor = 1e-12 * std::fmax(largest, 1e-300);
  damped_ = false;
  for (Eigen::Index k = 0; k < m_; ++k) {
    const double sk = std::fmax(s[k], 0.0);
    if (sk >= epsilon_) {
      inverse_values_[k] = 1.0 / std::fmax(sk, floor);
    } else {
      inverse_values_[k] = sk / (epsilon_ * epsilon_);
      damped_ = true;
    }
  }
  inverse_condition_ = largest > 0.0 ? std::sqrt(std::fmax(s[0], 0.0) / largest) : 0.0;
  vectors_ = eigen_.eigenvectors();
  lambda_.noalias() = vectors_ * inverse_values_.asDiagonal() * vectors_.transpose();
  lambda_ = scale_.asDiagonal() * lambda_ * scale_.asDiagonal();
  jbar_.noalias() = minv_jt_ * lambda_;
  null_.setIdentity(n_, n_);
  null_.noalias() -= jbar_ * j;
  return true;
}

}  // namespace motion::control
