#include "control/laws/pid.hpp"

#include <cmath>
#include <stdexcept>

#include "control/laws/law_support.hpp"

namespace motion::control {
namespace {

constexpr const char* kLaw = "pid";

/// Gains of one axis as the constructor requires them: each finite and ≥ 0.
bool gains_valid(const PidAxisGains& g) noexcept {
  for (const double v : {g.kp, g.ki, g.kd, g.kaw, g.kv, g.ka}) {
    if (!(std::isfinite(v) && v >= 0.0)) return false;
  }
  return true;
}

}  // namespace

PidController::PidController(Eigen::Index dof, const PidConfig& config, DynamicsModel* model)
    : n_(dof), config_(config), model_(model) {
  if (n_ < 1 || n_ > kMaxJoints) {
    throw std::invalid_argument(std::string(kLaw) + ": " + std::to_string(n_) + " axes, expected 1.." +
                                std::to_string(kMaxJoints));
  }
  require_limits(config.torque_limit_nm, n_, kLaw);
  validate_friction_feedforward(config.friction, n_, kLaw);
  for (Eigen::Index i = 0; i < n_; ++i) {
    const PidAxisGains& g = config.axis[i];
    require_non_negative(g.kp, kLaw, "kp", i);
    require_non_negative(g.ki, kLaw, "ki", i);
    require_non_negative(g.kd, kLaw, "kd", i);
    require_non_negative(g.kaw, kLaw, "kaw", i);
    require_non_negative(g.kv, kLaw, "kv", i);
    require_non_negative(g.ka, kLaw, "ka", i);
  }
  integral_.setZero(n_);
  gravity_.setZero(n_);
  mass_.setZero(n_, n_);
  unsaturated_.setZero(n_);
}

bool PidController::set_gains(const PidConfig& config) noexcept {
  for (Eigen::Index i = 0; i < n_; ++i) {
    if (!gains_valid(config.axis[i])) return false;
  }
  config_ = config;
  return true;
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
    unsaturated_[i] = g.kp * e + integral_[i] + g.kd * ed + feedforward;
  }
  tau = unsaturated_;
  const Saturation clipped = saturate(tau, config_.torque_limit_nm);

  for (Eigen::Index i = 0; i < n_; ++i) {
    const PidAxisGains& g = config_.axis[i];
    const double e = ref.position[i] - state.position[i];
    const double limit = config_.torque_limit_nm[i];
    const double unsat = unsaturated_[i];
    const double sat = tau[i];
    const bool saturated = clipped.side[i] != 0;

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
  }
  if (!tau.allFinite()) {
    tau.setZero();
    return LawStatus::kNonFinite;
  }
  return clipped.any ? LawStatus::kSaturated : LawStatus::kOk;
}

}  // namespace motion::control
