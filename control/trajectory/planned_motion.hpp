#pragma once

#include <cstdint>

#include "control/trajectory/quintic.hpp"
#include "control/trajectory/synchronized_move.hpp"
#include "control/trajectory/waypoint_path.hpp"

namespace motion::control {

/// How a planned motion is shaped.
enum class MotionShape : std::uint8_t {
  kQuintic = 0,    ///< rest-to-rest quintic, the shortest duration within the limits (or longer)
  kTrapezoid = 1,  ///< synchronized trapezoidal velocity, time-optimal under v and a
  kSCurve = 2,     ///< synchronized seven-segment S-curve, time-optimal under v, a and j
  kPath = 3,       ///< through timed waypoints (WaypointPath)
};

/// The one motion a group follows at a time, whatever its shape: planned outside or inside the
/// cycle, sampled in it. Planning validates before anything changes: on failure the previous
/// plan stays. Planning and sampling are allocation-free and RT-safe.
class PlannedMotion {
 public:
  /// A move from q0 to q1 within `limits`; a quintic takes at least `min_duration_s`.
  PlanStatus plan_move(MotionShape shape, const JointVector& q0, const JointVector& q1, const JointLimits& limits,
                       double min_duration_s = 0.0) noexcept;
  /// Through `points[k]` at `times_s[k]` (times_s[0] = 0, the start), within `limits`.
  PlanStatus plan_path(const JointVector* points, const double* times_s, int count, const JointLimits& limits) noexcept;

  /// Reference at t seconds after the start (held at the goal after the end). RT-safe.
  void sample(double t_s, JointReference& out) const noexcept;
  double duration() const noexcept { return duration_; }
  const JointVector& goal() const noexcept { return goal_; }
  MotionShape shape() const noexcept { return shape_; }

 private:
  MotionShape shape_ = MotionShape::kQuintic;
  double duration_ = 0.0;
  JointVector goal_;
  QuinticTrajectory quintic_;
  SynchronizedMove synchronized_;
  WaypointPath paths_[2];  ///< a new path is planned beside the one being followed
  int active_path_ = 0;
};

}  // namespace motion::control
