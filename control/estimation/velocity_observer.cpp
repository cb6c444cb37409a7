#include "control/estimation/velocity_observer.hpp"

#include <cmath>
#include <stdexcept>

namespace motion::control {

VelocityObserver::VelocityObserver(DynamicsModel& model, const VelocityObserverConfig& config, double period_s)
    : model_(model), config_(config), n_(model.dof()), period_(period_s), llt_(model.dof()) {
  const double wo = config.bandwidth_rad_s;
  if (!(wo > 0.0) || !std::isfinite(wo) || !(config.damping_ratio > 0.0) || !(period_s > 0.0)) {
    throw std::invalid_argument("velocity observer: bandwidth_rad_s, damping_ratio and period must be positive");
  }
  if (wo * period_s >= 1.0) {
    throw std::invalid_argument("velocity observer: bandwidth_rad_s × period must be below 1 (got " +
                                std::to_string(wo * period_s) + ")");
  }
  l1_ = 2.0 * config.damping_ratio * wo * period_s;
  l2_ = wo * wo * period_s;
  for (JointVector* v : {&q_, &v_, &acc_, &bias_, &fric_, &rhs_}) v->setZero(n_);
  m_.setZero(n_, n_);
  c_.setZero(n_, n_);
}

void VelocityObserver::reset(const JointVector& q, const JointVector& qd) noexcept {
  q_ = q;
  v_ = qd;
}

void VelocityObserver::update(const JointVector& q_measured, const JointVector& tau) noexcept {
  const double t = period_;
  if (config_.use_model) {
    model_.mass_matrix(q_, m_);
    model_.coriolis_matrix(q_, v_, c_);
    model_.gravity(q_, bias_);
    bias_.noalias() += c_ * v_;
    config_.friction.torque(v_, fric_);
    rhs_ = tau - bias_ - fric_;
    llt_.compute(m_);
    acc_ = rhs_;
    llt_.solveInPlace(acc_);
  } else {
    acc_.setZero(n_);
  }
  for (Eigen::Index i = 0; i < n_; ++i) {
    q_[i] += t * v_[i] + 0.5 * t * t * acc_[i];
    v_[i] += t * acc_[i];
    const double innovation = q_measured[i] - q_[i];
    q_[i] += l1_ * innovation;
    v_[i] += l2_ * innovation;
  }
}

}  // namespace motion::control
