#pragma once

#include "control/trajectory/planned_motion.hpp"
#include "daemon/cycle/group_command.hpp"

namespace motion::daemon {

/// Plans a trajectory command from `start` (the group's reference, at rest): the path passes
/// `start` at 0 and each waypoint at its time; an axis the command does not list holds where it
/// is. The limits are the axes' own, lowered to the command's bounds. Used by the cycle (which
/// decides) and by the command check on the non-RT side (which answers the client early).
/// RT-safe.
control::PlanStatus plan_trajectory(const GroupCommand& command, const control::JointVector& start,
                                    const control::JointLimits& axis_limits, control::PlannedMotion& out) noexcept;

}  // namespace motion::daemon
