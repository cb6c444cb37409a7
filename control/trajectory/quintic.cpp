#include "control/trajectory/quintic.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {

void QuinticTrajectory::plan(const JointVector& q0, const JointVector& q1, double duration_s) noexcept {
  q0_ = q0;
  q1_ = q1;
  duration_ = duration_s > 0.0 ? duration_s : 1.0;
}

void QuinticTrajectory::sample(double t_s, JointReference& out) const noexcept {
  const Eigen::Index n = q0_.size();
  out.position.resize(n);
  out.velocity.resize(n);
  out.acceleration.resize(n);
  const double T = duration_;
  const double s = std::clamp(t_s / T, 0.0, 1.0);
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double p = s3 * (10.0 - 15.0 * s + 6.0 * s2);
  const double dp = 30.0 * s2 * (1.0 - 2.0 * s + s2) / T;
  const double ddp = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2) / (T * T);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = q1_[i] - q0_[i];
    out.position[i] = q0_[i] + d * p;
    out.velocity[i] = d * dp;
    out.acceleration[i] = d * ddp;
  }
}

double QuinticTrajectory::minimum_duration(const JointVector& q0, const JointVector& q1, const JointVector& v_max,
                                           const JointVector& a_max, const JointVector& j_max) noexcept {
  double t = 0.0;
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    const double d = std::abs(q1[i] - q0[i]);
    if (i < v_max.size() && v_max[i] > 0.0) t = std::max(t, 15.0 * d / (8.0 * v_max[i]));
    if (i < a_max.size() && a_max[i] > 0.0) t = std::max(t, std::sqrt(10.0 * d / (std::sqrt(3.0) * a_max[i])));
    if (i < j_max.size() && j_max[i] > 0.0) t = std::max(t, std::cbrt(60.0 * d / j_max[i]));
  }
  return t;
}

}  // namespace motion::control
