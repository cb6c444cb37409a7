#include "control/estimation/filtered_difference.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motion::control {

FilteredDifference::FilteredDifference(Eigen::Index dof, double cutoff_hz, double period_s)
    : n_(dof), period_(period_s) {
  if (!(cutoff_hz > 0.0) || !(period_s > 0.0) || !std::isfinite(cutoff_hz) || !std::isfinite(period_s)) {
    throw std::invalid_argument("filtered difference: cutoff_hz and period_s must be positive");
  }
  alpha_ = period_s / (period_s + 1.0 / (2.0 * std::numbers::pi * cutoff_hz));
  q_prev_.setZero(n_);
  v_.setZero(n_);
}

void FilteredDifference::reset(const JointVector& q) noexcept {
  q_prev_ = q;
  v_.setZero(n_);
}

void FilteredDifference::update(const JointVector& q) noexcept {
  for (Eigen::Index i = 0; i < n_; ++i) {
    const double raw = (q[i] - q_prev_[i]) / period_;
    v_[i] += alpha_ * (raw - v_[i]);
    q_prev_[i] = q[i];
  }
}

}  // namespace motion::control
