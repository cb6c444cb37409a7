#include "control/laws/adaptive_ctc.hpp"

#include <algorithm>

#include "control/laws/law_support.hpp"

namespace motion::control {

AdaptiveCtcController::AdaptiveCtcController(Regressor& regressor, const AdaptiveCtcConfig& config)
    : regressor_(regressor), n_(regressor.dof()), config_(config) {
  const Eigen::Index p = regressor.parameters();
  require_limits(config.torque_limit_nm, n_, "adaptive_ctc");
  validate_friction_feedforward(config.friction, n_, "adaptive_ctc");
  for (Eigen::Index i = 0; i < n_; ++i) {
    require_positive(config.axis[i].lambda_rad_s, "adaptive_ctc", "lambda_rad_s", i);
    require_positive(config.axis[i].k_nm_s, "adaptive_ctc", "k_nm_s", i);
  }
  if (config.adaptation_gain.size() != p) {
    throw std::invalid_argument("adaptive_ctc: adaptation_gain has " + std::to_string(config.adaptation_gain.size()) +
                                " entries for " + std::to_string(p) + " parameters");
  }
  for (Eigen::Index k = 0; k < p; ++k) require_non_negative(config.adaptation_gain[k], "adaptive_ctc", "adaptation_gain", k);
  const bool boxed = config.parameter_min.size() != 0 || config.parameter_max.size() != 0;
  regressor_.nominal(pi0_);
  if (boxed) {
    if (config.parameter_min.size() != p || config.parameter_max.size() != p) {
      throw std::invalid_argument("adaptive_ctc: parameter_min and parameter_max must both have one entry per parameter");
    }
    for (Eigen::Index k = 0; k < p; ++k) {
      if (!(config.parameter_min[k] <= pi0_[k] && pi0_[k] <= config.parameter_max[k])) {
        throw std::invalid_argument("adaptive_ctc: parameter " + std::to_string(k) +
                                    ": the box must contain the nominal value");
      }
    }
  }
  pi_ = pi0_;
  rate_.setZero(p);
  y_.setZero(n_, p);
  known_.setZero(n_);
  r_.setZero(n_);
  v_.setZero(n_);
  a_.setZero(n_);
  r_adapt_.setZero(n_);
}

void AdaptiveCtcController::reset(const JointState&) noexcept { pi_ = pi0_; }

LawStatus AdaptiveCtcController::update(const JointReference& ref, const JointState& state, double dt,
                                        JointVector& tau) noexcept {
  tau.resize(n_);
  if (!inputs_finite(ref, state)) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  sliding_reference(config_.axis, n_, ref, state, r_, v_, a_);
  regressor_.compute(state.position, state.velocity, v_, a_, y_, known_);
  tau = known_;
  tau.noalias() += y_ * pi_;
  for (Eigen::Index i = 0; i < n_; ++i) tau[i] += config_.axis[i].k_nm_s * r_[i];
  add_friction_feedforward(config_.friction, ref.velocity, state.velocity, tau);
  if (!tau.allFinite()) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  const Saturation sat = saturate(tau, config_.torque_limit_nm);

  // A clipped joint asking for more in the clipped direction cannot be helped by adapting.
  for (Eigen::Index i = 0; i < n_; ++i) {
    r_adapt_[i] = (sat.side[i] > 0 && r_[i] > 0.0) || (sat.side[i] < 0 && r_[i] < 0.0) ? 0.0 : r_[i];
  }
  rate_.noalias() = y_.transpose() * r_adapt_;
  pi_ += dt * config_.adaptation_gain.cwiseProduct(rate_);
  if (config_.parameter_min.size() != 0) pi_ = pi_.cwiseMax(config_.parameter_min).cwiseMin(config_.parameter_max);
  if (!pi_.allFinite()) pi_ = pi0_;
  return sat.any ? LawStatus::kSaturated : LawStatus::kOk;
}

}  // namespace motion::control
