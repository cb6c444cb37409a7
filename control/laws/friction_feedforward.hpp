#pragma once

#include <cstdint>

#include "control/models/friction.hpp"

namespace motion::control {

enum class FrictionVelocity : std::uint8_t {
  kReference,  ///< evaluate τ̂f at the reference velocity (no measurement noise, the usual choice)
  kMeasured,   ///< at the estimated joint velocity
};

/// Friction compensation added to a law's output: τ̂f(v), Coulomb + viscous + Stribeck with a
/// smoothed sign (control/models/friction.hpp), parameters per axis. Plain values.
struct FrictionFeedforwardConfig {
  bool enabled = false;
  FrictionVelocity velocity = FrictionVelocity::kReference;
  JointFriction friction{};
};

/// Adds τ̂f to `tau` for the first tau.size() joints. RT-safe.
inline void add_friction_feedforward(const FrictionFeedforwardConfig& config, const JointVector& reference_velocity,
                                     const JointVector& measured_velocity, JointVector& tau) noexcept {
  if (!config.enabled) return;
  const JointVector& v = config.velocity == FrictionVelocity::kReference ? reference_velocity : measured_velocity;
  for (Eigen::Index i = 0; i < tau.size(); ++i) tau[i] += config.friction.joint[i].torque(v[i]);
}

/// Throws std::invalid_argument if an enabled axis's friction parameters are invalid.
void validate_friction_feedforward(const FrictionFeedforwardConfig& config, Eigen::Index n, const char* law);

}  // namespace motion::control
