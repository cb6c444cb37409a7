#include "control/estimation/filtered_difference.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motion::control {

FilteredDifference::FilteredDifference(Eigen::Index dof, double cutoff_hz, double nominal_period_s)
    : n_(dof), omega_c_(2.0 * std::numbers::pi * cutoff_hz), period_s_(nominal_period_s) {
  if (!(cutoff_hz > 0.0) || !(nominal_period_s > 0.0) || !std::isfinite(cutoff_hz) ||
      !std::isfinite(nominal_period_s)) {
    throw std::invalid_argument("filtered difference: cutoff_hz and nominal_period_s must be positive");
  }
  if (dof < 1 || dof > kMaxJoints) throw std::invalid_argument("filtered difference: dof outside 1..kMaxJoints");
  q_prev_.setZero(n_);
  v_.setZero(n_);
}

void FilteredDifference::reset(const JointVector& q) noexcept {
  q_prev_ = q;
  v_.setZero(n_);
  for (Eigen::Index i = 0; i < n_; ++i) primed_[static_cast<std::size_t>(i)] = true;
}

void FilteredDifference::update(const JointVector& q) noexcept {
  for (Eigen::Index i = 0; i < n_; ++i) update(i, q[i], period_s_);
}

void FilteredDifference::update(Eigen::Index axis, double q, double h_s) noexcept {
  bool& primed = primed_[static_cast<std::size_t>(axis)];
  if (primed && h_s > 0.0) {
    const double raw = (q - q_prev_[axis]) / h_s;
    v_[axis] += (1.0 - std::exp(-omega_c_ * h_s)) * (raw - v_[axis]);
  }
  q_prev_[axis] = q;
  primed = true;
}

}  // namespace motion::control
