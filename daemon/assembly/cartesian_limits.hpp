#pragma once

#include <array>
#include <string>
#include <vector>

#include "control/kinematics/kinematics.hpp"
#include "control/trajectory/cartesian_trajectory.hpp"
#include "control/trajectory/limits.hpp"
#include "rt/capacities.hpp"

namespace motion::daemon {

/// The largest |q̇ᵢ| and |q̈ᵢ| of an accepted Cartesian path, sampled every `dt_s` over its
/// duration and at its end. Non-RT (a loop over the whole path).
struct JointPeaks {
  std::array<double, rt::kMaxAxes> velocity_rad_s{};
  std::array<double, rt::kMaxAxes> acceleration_rad_s2{};
};
JointPeaks joint_peaks(control::CartesianTrajectory& path, Eigen::Index dof, double dt_s);

/// The first axis whose velocity or acceleration limit the peaks exceed, as a sentence ("needs
/// 2.3 rad/s on axis a1, above its velocity limit 2"); empty when none does.
std::string limit_excess(const JointPeaks& peaks, const control::JointLimits& limits, const std::vector<std::string>& axes);

/// A Cartesian line of the tool point from FK(from) to `target_m`, checked before anything moves
/// (the command check of `motionctl move --cartesian`): walked for reach, joint limits and
/// singularity from `from`, then timed. A quintic's joint rates scale exactly with the duration
/// T (q̇ ∝ 1/T, q̈ ∝ 1/T²), so the shortest T the axes allow follows from one walk at T = 1 s:
/// T_min = maxᵢ max(v̂ᵢ / v_maxᵢ, √(âᵢ / a_maxᵢ)). Without a duration the line takes
/// max(1.05 T_min, 0.1 s); a given one below T_min is refused. Non-RT.
struct LinePlan {
  std::string refusal;      ///< empty: accepted
  double duration_s = 0.0;  ///< accepted: how long the line takes
};
LinePlan plan_cartesian_line(control::Kinematics& kinematics, const control::JointVector& from,
                             const control::Vec3& target_m, double duration_s, const control::JointLimits& limits,
                             const std::vector<std::string>& axes);

}  // namespace motion::daemon
