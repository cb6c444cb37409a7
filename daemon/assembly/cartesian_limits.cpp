#include "daemon/assembly/cartesian_limits.hpp"

#include <cmath>
#include <sstream>

#include "daemon/cycle/cartesian_path.hpp"

namespace motion::daemon {
namespace {

constexpr double kLineMargin = 1.05;      // the sampled peak may fall just short of the true one
constexpr double kMinLineDuration_s = 0.1;
constexpr double kPeakStep_s = 1e-3;

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

}  // namespace

JointPeaks joint_peaks(control::CartesianTrajectory& path, Eigen::Index dof, double dt_s) {
  JointPeaks peaks;
  control::JointReference ref;
  ref.resize(dof);
  const double end = path.duration_s();
  const auto steps = static_cast<long>(std::ceil(end / dt_s));
  for (long k = 0; k <= steps; ++k) {
    if (path.sample(std::fmin(static_cast<double>(k) * dt_s, end), ref) != control::KinematicsStatus::kOk) continue;
    for (Eigen::Index i = 0; i < dof && i < static_cast<Eigen::Index>(rt::kMaxAxes); ++i) {
      const auto a = static_cast<std::size_t>(i);
      peaks.velocity_rad_s[a] = std::fmax(peaks.velocity_rad_s[a], std::abs(ref.velocity[i]));
      peaks.acceleration_rad_s2[a] = std::fmax(peaks.acceleration_rad_s2[a], std::abs(ref.acceleration[i]));
    }
  }
  return peaks;
}

std::string limit_excess(const JointPeaks& peaks, const control::JointLimits& limits, const std::vector<std::string>& axes) {
  for (Eigen::Index i = 0; i < limits.velocity.size() && i < static_cast<Eigen::Index>(axes.size()); ++i) {
    const auto a = static_cast<std::size_t>(i);
    if (peaks.velocity_rad_s[a] > limits.velocity[i]) {
      return "needs " + fmt(peaks.velocity_rad_s[a]) + " rad/s on axis " + axes[a] + ", above its velocity limit " +
             fmt(limits.velocity[i]);
    }
    if (peaks.acceleration_rad_s2[a] > limits.acceleration[i]) {
      return "needs " + fmt(peaks.acceleration_rad_s2[a]) + " rad/s^2 on axis " + axes[a] +
             ", above its acceleration limit " + fmt(limits.acceleration[i]);
    }
  }
  return {};
}

LinePlan plan_cartesian_line(control::Kinematics& kin, const control::JointVector& from, const control::Vec3& target_m,
                             double duration_s, const control::JointLimits& limits, const std::vector<std::string>& axes) {
  LinePlan plan;
  if (kin.dof() < kin.task_dim()) {
    plan.refusal = "the robot has fewer joints (" + std::to_string(kin.dof()) + ") than the tool point has coordinates";
    return plan;
  }
  control::TaskPose pose;
  if (const control::KinematicsStatus s = kin.forward(from, pose); s != control::KinematicsStatus::kOk) {
    plan.refusal = std::string("the tool point of the group's position is unknown: ") + control::to_string(s);
    return plan;
  }
  control::CartesianCurve curve = control::CartesianCurve::line(pose.position_m, pose.position_m);
  control::ArcTimeLaw law;
  if (!make_line(pose.position_m, target_m, 1.0, curve, law)) {
    plan.refusal = "the target is not finite";
    return plan;
  }
  control::CartesianTrajectory line(kin, curve, law);
  const control::PathCheck check = line.check(from);
  if (check.status != control::KinematicsStatus::kOk) {
    plan.refusal = "the line from the tool point is refused: " + control::describe(check);
    return plan;
  }
  const JointPeaks at_one_second = joint_peaks(line, kin.dof(), kPeakStep_s);
  double shortest = 0.0;
  std::string by;  // the axis and limit that set it
  for (Eigen::Index i = 0; i < kin.dof(); ++i) {
    const auto a = static_cast<std::size_t>(i);
    const std::string name = a < axes.size() ? axes[a] : std::to_string(a);
    const double by_velocity = at_one_second.velocity_rad_s[a] / limits.velocity[i];
    const double by_acceleration = std::sqrt(at_one_second.acceleration_rad_s2[a] / limits.acceleration[i]);
    if (by_velocity > shortest) {
      shortest = by_velocity;
      by = "the velocity limit of axis " + name;
    }
    if (by_acceleration > shortest) {
      shortest = by_acceleration;
      by = "the acceleration limit of axis " + name;
    }
  }
  if (duration_s > 0.0 && duration_s < shortest) {
    plan.refusal = "the line needs at least " + fmt(shortest) + " s (" + by + "), not " + fmt(duration_s) + " s";
    return plan;
  }
  plan.duration_s = duration_s > 0.0 ? duration_s : std::fmax(kLineMargin * shortest, kMinLineDuration_s);
  return plan;
}

}  // namespace motion::daemon
