#include "control/trajectory/planned_motion.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {

PlanStatus PlannedMotion::plan_move(MotionShape shape, const JointVector& q0, const JointVector& q1,
                                    const JointLimits& limits, double min_duration_s) noexcept {
  if (q0.size() != q1.size() || !q0.allFinite() || !q1.allFinite() || !std::isfinite(min_duration_s)) {
    return PlanStatus::kInvalidInput;
  }
  switch (shape) {
    case MotionShape::kQuintic: {
      if ((limits.velocity.array() <= 0.0).any() || (limits.acceleration.array() <= 0.0).any() ||
          (limits.jerk.array() <= 0.0).any() || !limits.velocity.allFinite() || !limits.acceleration.allFinite() ||
          !limits.jerk.allFinite()) {
        return PlanStatus::kInvalidLimits;
      }
      const double shortest =
          QuinticTrajectory::minimum_duration(q0, q1, limits.velocity, limits.acceleration, limits.jerk);
      quintic_.plan(q0, q1, std::max({shortest, min_duration_s, 1e-3}));
      duration_ = quintic_.duration();
      break;
    }
    case MotionShape::kTrapezoid:
    case MotionShape::kSCurve: {
      const PlanStatus s = synchronized_.plan(
          shape == MotionShape::kTrapezoid ? ProfileShape::kTrapezoid : ProfileShape::kSCurve, q0, q1, limits);
      if (s != PlanStatus::kOk) return s;
      duration_ = synchronized_.duration();
      break;
    }
    case MotionShape::kPath: return PlanStatus::kInvalidInput;  // use plan_path
  }
  shape_ = shape;
  goal_ = q1;
  return PlanStatus::kOk;
}

PlanStatus PlannedMotion::plan_path(const JointVector* points, const double* times_s, int count,
                                    const JointLimits& limits) noexcept {
  if (count < 2 || points == nullptr || times_s == nullptr || times_s[0] != 0.0) return PlanStatus::kInvalidInput;
  WaypointPath& next = paths_[1 - active_path_];
  const PlanStatus s = next.plan(points, times_s, count, limits);
  if (s != PlanStatus::kOk) return s;
  active_path_ = 1 - active_path_;
  shape_ = MotionShape::kPath;
  duration_ = next.end_time();
  goal_ = points[count - 1];
  return PlanStatus::kOk;
}

void PlannedMotion::sample(double t_s, JointReference& out) const noexcept {
  switch (shape_) {
    case MotionShape::kQuintic: quintic_.sample(t_s, out); return;
    case MotionShape::kTrapezoid:
    case MotionShape::kSCurve: synchronized_.sample(t_s, out); return;
    case MotionShape::kPath: paths_[active_path_].sample(t_s, out); return;
  }
}

}  // namespace motion::control
