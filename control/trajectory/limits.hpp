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

/// Relative slack allowed when checking a planned profile against its limits (round-off only).
inline constexpr double kLimitTolerance = 1e-9;

}  // namespace motion::control
