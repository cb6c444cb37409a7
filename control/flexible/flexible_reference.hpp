#pragma once

#include "control/flexible/flexible_controller.hpp"
#include "control/trajectory/quintic.hpp"

namespace motion::control {

/// Samples a rest-to-rest quintic with its jerk and snap, which the elastic laws feed forward:
/// q = q0 + D (10 s³ − 15 s⁴ + 6 s⁵), s = t/T clamped to [0, 1]. RT-safe.
void sample_flexible_reference(const QuinticTrajectory& trajectory, double t_s, FlexibleReference& out) noexcept;

}  // namespace motion::control
