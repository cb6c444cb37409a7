#pragma once

#include <cstdint>

#include "control/types.hpp"

namespace motion::control {

/// Per-joint kinematic limits a generator must respect (rad/s, rad/s², rad/s³).
struct JointLimits {
  JointVector velocity;
  JointVector acceleration;
  JointVector jerk;  ///< ignored by generators that are not jerk-limited
};

enum class PlanStatus : std::uint8_t {
  kOk = 0,
  kInvalidInput = 1,    ///< non-finite positions/times, sizes that do not match, too many points
  kInvalidLimits = 2,   ///< a limit is ≤ 0 or not finite
  kExceedsLimits = 3,   ///< the requested motion (e.g. waypoint times) needs more than the limits
};

/// `axis` lowered to a command's bounds where one is given (> 0); never raised. RT-safe.
inline JointLimits bounded(const JointLimits& axis, double v, double a, double j) noexcept {
  JointLimits l = axis;
  for (Eigen::Index i = 0; i < l.velocity.size(); ++i) {
    if (v > 0.0 && v < l.velocity[i]) l.velocity[i] = v;
    if (a > 0.0 && a < l.acceleration[i]) l.acceleration[i] = a;
    if (j > 0.0 && j < l.jerk[i]) l.jerk[i] = j;
  }
  return l;
}

/// Relative slack allowed when checking a planned profile against its limits (round-off only).
inline constexpr double kLimitTolerance = 1e-9;

}  // namespace motion::control
