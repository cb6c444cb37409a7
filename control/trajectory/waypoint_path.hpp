#pragma once

#include <array>

#include "control/trajectory/limits.hpp"
#include "rt/capacities.hpp"

namespace motion::control {

/// Points of one path: a trajectory command's waypoints and the start.
inline constexpr int kMaxWaypoints = static_cast<int>(rt::kMaxPathPoints);

/// A joint-space path through waypoints at given times: one quintic per joint and segment,
/// continuous in position, velocity and acceleration, at rest at the first and last point.
/// Interior velocities follow the neighbouring slopes (their mean, or zero where the path turns
/// back, so no joint overshoots a waypoint); interior accelerations are zero.
/// Planning computes each segment's exact peak |v|, |a|, |j| (roots of the derivative
/// polynomials) and rejects the path if any exceeds its limit. Planning and sampling are RT-safe.
class WaypointPath {
 public:
  /// `points[k]` is reached at `times_s[k]`; times strictly increasing, times_s[0] the start.
  PlanStatus plan(const JointVector* points, const double* times_s, int count, const JointLimits& limits) noexcept;
  /// Reference at t (clamped to the path's time span). RT-safe.
  void sample(double t_s, JointReference& out) const noexcept;
  void sample_jerk(double t_s, JointVector& jerk) const noexcept;

  double start_time() const noexcept { return times_[0]; }
  double end_time() const noexcept { return times_[count_ - 1]; }
  /// Peaks over the planned path, per joint.
  const JointVector& peak_velocity() const noexcept { return peak_v_; }
  const JointVector& peak_acceleration() const noexcept { return peak_a_; }
  const JointVector& peak_jerk() const noexcept { return peak_j_; }

 private:
  using Coefficients = std::array<double, 6>;  // c0 + c1 τ + … + c5 τ⁵
  int segment_at(double t) const noexcept;

  int count_ = 0;
  Eigen::Index n_ = 0;
  std::array<double, kMaxWaypoints> times_{};
  std::array<std::array<Coefficients, kMaxJoints>, kMaxWaypoints - 1> coef_{};
  JointVector peak_v_, peak_a_, peak_j_;
};

}  // namespace motion::control
