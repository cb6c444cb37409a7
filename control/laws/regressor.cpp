#include "control/laws/regressor.hpp"

#include <stdexcept>
#include <string>

namespace motion::control {

ExtendedRegressor::ExtendedRegressor(DynamicsModel& model, const ExtendedRegressorConfig& config)
    : model_(model), config_(config), n_(model.dof()), p_(0) {
  if (config.torque_scale) p_ += n_;
  if (config.constant_bias) p_ += n_;
  for (Eigen::Index i = 0; i < n_; ++i) {
    const int s = config.coupling_source[i];
    if (s < -1 || s >= n_) {
      throw std::invalid_argument("regressor: axis " + std::to_string(i) + ": coupling source " + std::to_string(s) +
                                  " is not an axis of the group");
    }
    if (s >= 0) ++p_;
  }
  if (p_ == 0) throw std::invalid_argument("regressor: no parameter chosen (scale, bias or coupling)");
  m_.setZero(n_, n_);
  c_.setZero(n_, n_);
  g_.setZero(n_);
  tau0_.setZero(n_);
}

void ExtendedRegressor::nominal(ParamVector& pi) const noexcept {
  pi.setZero(p_);
  if (config_.torque_scale) pi.head(n_).setOnes();
}

void ExtendedRegressor::compute(const JointVector& q, const JointVector& qd, const JointVector& v,
                                const JointVector& a, RegressorMatrix& y, JointVector& tau_known) noexcept {
  y.setZero(n_, p_);
  model_.mass_matrix(q, m_);
  model_.coriolis_matrix(q, qd, c_);
  model_.gravity(q, g_);
  tau0_.noalias() = m_ * a;
  tau0_.noalias() += c_ * v;
  tau0_ += g_;
  Eigen::Index col = 0;
  if (config_.torque_scale) {
    for (Eigen::Index i = 0; i < n_; ++i) y(i, col + i) = tau0_[i];
    col += n_;
    tau_known.setZero(n_);
  } else {
    tau_known = tau0_;
  }
  if (config_.constant_bias) {
    for (Eigen::Index i = 0; i < n_; ++i) y(i, col + i) = 1.0;
    col += n_;
  }
  for (Eigen::Index i = 0; i < n_; ++i) {
    const int s = config_.coupling_source[i];
    if (s >= 0) y(i, col++) = qd[s];
  }
}

}  // namespace motion::control
