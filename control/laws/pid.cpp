#include "control/laws/pid.hpp"

#include <cmath>

namespace motion::control {

PidController::PidController(Eigen::Index dof, const PidConfig& config, DynamicsModel* model) noexcept
    : n_(dof), config_(config), model_(model) {
  integral_.setZero(n_);
  gravity_.setZero(n_);
  mass_.setZero(n_, n_);
}

void PidController::reset(const JointState&) noexcept { integral_.setZero(n_); }

LawStatus PidController::update(const JointReference& ref, const JointState& state, double dt,
                                JointVector& tau) noexcept {
  tau.resize(n_);
  if (!ref.position.allFinite() || !ref.velocity.allFinite() || !state.position.allFinite() ||
      !state.velocity.allFinite()) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  if (model_ != nullptr && config_.gravity_feedforward) {
    model_->gravity(state.position, gravity_);
  } else {
    gravity_.setZero(n_);
  }
  if (model_ != nullptr && config_.acceleration_feedforward) {
    model_->mass_matrix(state.position, mass_);
  }

  bool any_saturated = false;
  for (Eigen::Index i = 0; i < n_; ++i) {
    const PidAxisGains& g = config_.axis[i];
    const double e = ref.position[i] - state.position[i];
    const double ed = ref.velocity[i] - state.velocity[i];
    double feedforward = gravity_[i] + g.kv * ref.velocity[i] + g.ka * ref.acceleration[i];
    if (config_.friction.enabled) {
      const double v = config_.friction.velocity == FrictionVelocity::kReference ? ref.velocity[i] : state.velocity[i];
      feedforward += config_.friction.friction.joint[i].torque(v);
    }
    if (model_ != nullptr && config_.acceleration_feedforward) {
      feedforward += mass_(i, i) * ref.acceleration[i];
    }
    const double limit = config_.torque_limit_nm[i];
    const double unsat = g.kp * e + integral_[i] + g.kd * ed + feedforward;
    const double sat = std::fmax(-limit, std::fmin(limit, unsat));
    const bool saturated = sat != unsat;
    any_saturated = any_saturated || saturated;

    switch (config_.anti_windup) {
      case AntiWindup::kNone:
        integral_[i] += g.ki * e * dt;
        break;
      case AntiWindup::kConditional:
        // Integrate only when that cannot push the output further into the limit.
        if (!saturated || (unsat > limit && e < 0.0) || (unsat < -limit && e > 0.0)) {
          integral_[i] += g.ki * e * dt;
        }
        break;
      case AntiWindup::kBackCalculation: {
        // Tracking time constant Tt = sqrt(Ti Td) (Åström–Hägglund) unless kaw is given.
        double kaw = g.kaw;
        if (kaw <= 0.0 && g.ki > 0.0 && g.kp > 0.0) {
          const double ti = g.kp / g.ki;
          const double td = g.kd / g.kp;
          kaw = 1.0 / std::sqrt(ti * std::fmax(td, ti * 1e-2));
        }
        integral_[i] += (g.ki * e + kaw * (sat - unsat)) * dt;
        break;
      }
    }
    tau[i] = sat;
  }
  if (!tau.allFinite()) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  return any_saturated ? LawStatus::kSaturated : LawStatus::kOk;
}

}  // namespace motion::control
