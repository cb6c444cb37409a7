#include "control/laws/computed_torque.hpp"

#include "control/laws/law_support.hpp"

namespace motion::control {

ComputedTorqueController::ComputedTorqueController(DynamicsModel& model, const CtcConfig& config)
    : model_(model), n_(model.dof()), config_(config) {
  require_limits(config.torque_limit_nm, n_, "computed_torque");
  validate_friction_feedforward(config.friction, n_, "computed_torque");
  kp_.setZero(n_);
  kd_.setZero(n_);
  ki_.setZero(n_);
  a_.setZero(n_);
  integral_.setZero(n_);
  for (Eigen::Index i = 0; i < n_; ++i) {
    const CtcAxisGains& g = config.axis[i];
    require_positive(g.natural_frequency_rad_s, "computed_torque", "natural_frequency_rad_s", i);
    require_positive(g.damping_ratio, "computed_torque", "damping_ratio", i);
    const double wn = g.natural_frequency_rad_s;
    if (config.integral) {
      const double c = 1.0 + 2.0 * g.damping_ratio;
      kp_[i] = c * wn * wn;
      kd_[i] = c * wn;
      ki_[i] = wn * wn * wn;
    } else {
      kp_[i] = wn * wn;
      kd_[i] = 2.0 * g.damping_ratio * wn;
    }
  }
}

LawStatus ComputedTorqueController::update(const JointReference& ref, const JointState& state, double dt_s,
                                           JointVector& tau) noexcept {
  tau.resize(n_);
  if (!inputs_finite(ref, state)) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  for (Eigen::Index i = 0; i < n_; ++i) {
    a_[i] = ref.acceleration[i] + kd_[i] * (ref.velocity[i] - state.velocity[i]) +
            kp_[i] * (ref.position[i] - state.position[i]) + ki_[i] * integral_[i];
  }
  model_.inverse_dynamics(state.position, state.velocity, a_, tau);
  add_friction_feedforward(config_.friction, ref.velocity, state.velocity, tau);
  if (!tau.allFinite()) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  const bool saturated = saturate(tau, config_.torque_limit_nm).any;
  if (config_.integral && !saturated) {
    for (Eigen::Index i = 0; i < n_; ++i) integral_[i] += dt_s * (ref.position[i] - state.position[i]);
  }
  return saturated ? LawStatus::kSaturated : LawStatus::kOk;
}

}  // namespace motion::control
