#include "control/laws/sampled_gain_limit.hpp"

#include <cmath>

namespace motion::control {

SampledGainLimit::SampledGainLimit(Eigen::Index task_dim) : m_(task_dim), eigen_(kMaxTaskDim) {
  a_.setZero(m_, m_);
  w_.setZero(m_, m_);
  k_.setZero(m_, m_);
  b_.setZero(m_, m_);
  root_.setZero(m_);
  cut_.setOnes(m_);
}

bool SampledGainLimit::limit(const TaskVector& gain, const TaskMatrix& lambda_inverse, double bound,
                             TaskMatrix& out) noexcept {
  root_ = gain.cwiseSqrt();
  a_ = root_.asDiagonal() * lambda_inverse * root_.asDiagonal();
  eigen_.compute(a_);
  const auto& d = eigen_.eigenvalues();
  if (!(d[m_ - 1] > bound)) {
    out.setZero(m_, m_);
    out.diagonal() = gain;
    return false;
  }
  for (Eigen::Index j = 0; j < m_; ++j) cut_[j] = d[j] > bound ? bound / d[j] : 1.0;
  w_ = eigen_.eigenvectors();
  out.noalias() = w_ * cut_.asDiagonal() * w_.transpose();
  out = root_.asDiagonal() * out * root_.asDiagonal();
  return true;
}

void SampledGainLimit::compute(const TaskVector& stiffness, const TaskVector& damping,
                               const TaskMatrix& lambda_inverse, double rate_bound) noexcept {
  const bool k_cut = limit(stiffness, lambda_inverse, rate_bound * rate_bound, k_);
  const bool b_cut = limit(damping, lambda_inverse, rate_bound, b_);
  limited_ = k_cut || b_cut;
}

}  // namespace motion::control
