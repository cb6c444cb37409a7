#include "control/trajectory/synchronized_move.hpp"

#include <cmath>
#include <limits>

namespace motion::control {
namespace {

bool limits_valid(const JointVector& l, Eigen::Index n) noexcept {
  if (l.size() != n) return false;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(l[i]) || l[i] <= 0.0) return false;
  }
  return true;
}

}  // namespace

PlanStatus SynchronizedMove::plan(ProfileShape shape, const JointVector& q0, const JointVector& q1,
                                  const JointLimits& limits) noexcept {
  const Eigen::Index n = q0.size();
  if (q1.size() != n || n == 0 || !q0.allFinite() || !q1.allFinite()) return PlanStatus::kInvalidInput;
  if (!limits_valid(limits.velocity, n) || !limits_valid(limits.acceleration, n)) return PlanStatus::kInvalidLimits;
  if (shape == ProfileShape::kSCurve && !limits_valid(limits.jerk, n)) return PlanStatus::kInvalidLimits;
  q0_ = q0;
  delta_ = q1 - q0;
  double v = std::numeric_limits<double>::infinity();
  double a = v, j = v;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = std::abs(delta_[i]);
    if (d == 0.0) continue;
    v = std::fmin(v, limits.velocity[i] / d);
    a = std::fmin(a, limits.acceleration[i] / d);
    if (shape == ProfileShape::kSCurve) j = std::fmin(j, limits.jerk[i] / d);
  }
  if (!std::isfinite(v)) {  // nothing moves: a zero-length profile
    return profile_.plan_trapezoid(0.0, 1.0, 1.0);
  }
  return shape == ProfileShape::kSCurve ? profile_.plan_scurve(1.0, v, a, j) : profile_.plan_trapezoid(1.0, v, a);
}

void SynchronizedMove::sample(double t, JointReference& out) const noexcept {
  const Profile1d::Sample s = profile_.sample(t);
  out.position = q0_ + s.p * delta_;
  out.velocity = s.v * delta_;
  out.acceleration = s.a * delta_;
}

void SynchronizedMove::sample_jerk(double t, JointVector& jerk) const noexcept {
  jerk = profile_.sample(t).j * delta_;
}

}  // namespace motion::control
