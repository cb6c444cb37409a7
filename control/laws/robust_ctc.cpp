#include "control/laws/robust_ctc.hpp"

#include "control/laws/law_support.hpp"

namespace motion::control {

RobustCtcController::RobustCtcController(Regressor& regressor, const RobustCtcConfig& config)
    : regressor_(regressor), n_(regressor.dof()), config_(config) {
  require_limits(config.torque_limit_nm, n_, "robust_ctc");
  validate_friction_feedforward(config.friction, n_, "robust_ctc");
  for (Eigen::Index i = 0; i < n_; ++i) {
    require_positive(config.axis[i].lambda_rad_s, "robust_ctc", "lambda_rad_s", i);
    require_positive(config.axis[i].k_nm_s, "robust_ctc", "k_nm_s", i);
  }
  require_non_negative(config.rho, "robust_ctc", "rho", 0);
  require_positive(config.epsilon, "robust_ctc", "epsilon", 0);
  regressor_.nominal(pi0_);
  w_.setZero(regressor_.parameters());
  y_.setZero(n_, regressor_.parameters());
  known_.setZero(n_);
  r_.setZero(n_);
  v_.setZero(n_);
  a_.setZero(n_);
}

LawStatus RobustCtcController::update(const JointReference& ref, const JointState& state, double,
                                      JointVector& tau) noexcept {
  tau.resize(n_);
  if (!inputs_finite(ref, state)) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  sliding_reference(config_.axis, n_, ref, state, r_, v_, a_);
  regressor_.compute(state.position, state.velocity, v_, a_, y_, known_);
  w_.noalias() = y_.transpose() * r_;
  const double norm = w_.norm();
  const double scale = config_.rho / (norm > config_.epsilon ? norm : config_.epsilon);
  w_ = pi0_ + scale * w_;
  tau = known_;
  tau.noalias() += y_ * w_;
  for (Eigen::Index i = 0; i < n_; ++i) tau[i] += config_.axis[i].k_nm_s * r_[i];
  add_friction_feedforward(config_.friction, ref.velocity, state.velocity, tau);
  if (!tau.allFinite()) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  return saturate(tau, config_.torque_limit_nm).any ? LawStatus::kSaturated : LawStatus::kOk;
}

}  // namespace motion::control
