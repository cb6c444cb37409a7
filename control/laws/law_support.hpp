#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/laws/controller.hpp"

namespace motion::control {

/// True when reference and state are finite over the first n joints. RT-safe.
inline bool inputs_finite(const JointReference& ref, const JointState& state) noexcept {
  return ref.position.allFinite() && ref.velocity.allFinite() && ref.acceleration.allFinite() &&
         state.position.allFinite() && state.velocity.allFinite();
}

/// Set-up check for one per-axis parameter; throws std::invalid_argument naming law, axis and key.
inline void require_positive(double value, const char* law, const char* key, Eigen::Index axis) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(law) + ": axis " + std::to_string(axis) + ": " + key +
                                " must be positive and finite (got " + std::to_string(value) + ")");
  }
}

inline void require_non_negative(double value, const char* law, const char* key, Eigen::Index axis) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw std::invalid_argument(std::string(law) + ": axis " + std::to_string(axis) + ": " + key +
                                " must be non-negative and finite (got " + std::to_string(value) + ")");
  }
}

/// Checks the torque limits of a law: one per joint, positive. Throws std::invalid_argument.
inline void require_limits(const JointVector& limit, Eigen::Index n, const char* law) {
  if (limit.size() != n) {
    throw std::invalid_argument(std::string(law) + ": torque_limit_nm has " + std::to_string(limit.size()) +
                                " entries for " + std::to_string(n) + " axes");
  }
  for (Eigen::Index i = 0; i < n; ++i) require_positive(limit[i], law, "torque_limit_nm", i);
}

}  // namespace motion::control
