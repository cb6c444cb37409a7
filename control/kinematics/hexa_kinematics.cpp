#include "control/kinematics/hexa_kinematics.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "control/kinematics/arm_angle.hpp"

namespace motion::control {
namespace {

constexpr double kParallelDetFloor = 1e-12;

bool finite6(const JointVector& q) noexcept { return q.size() == 6 && q.allFinite(); }

}  // namespace

HexaKinematics::HexaKinematics(const HexaGeometry& geometry) : g_(geometry) {
  const ParameterProblem problem = hexa_geometry_problem(g_);
  if (problem) throw std::invalid_argument("hexa geometry: " + problem.key + " " + problem.what);
  constexpr double kPi = 3.14159265358979323846;
  for (int k = 0; k < 3; ++k) {
    const double centre = 2.0 * kPi * k / 3.0;
    for (int side = 0; side < 2; ++side) {
      const int i = 2 * k + side;
      const double sign = side == 0 ? -1.0 : 1.0;
      const double phi = centre + sign * g_.base_half_angle_rad;
      const double psi = centre + sign * g_.platform_half_angle_rad;
      a_[i] = Vec3(std::cos(phi), std::sin(phi), 0.0);
      s_[i] = g_.base_radius_m * a_[i];
      c_[i] = g_.platform_radius_m * Vec3(std::cos(psi), std::sin(psi), 0.0);
    }
  }
  const Vec3 gap = s_[0] + g_.upper_arm_m * a_[0] - c_[0];
  home_.position_m = Vec3(0.0, 0.0, -std::sqrt(g_.forearm_m * g_.forearm_m - gap.squaredNorm()));
  home_.rotation.setIdentity();
  warm_ = home_;
}

void HexaKinematics::arm_vectors(const TaskPose& pose, const HexaVector& theta, Vec3* w, Vec3* r,
                                 Vec3* t) const noexcept {
  const double lu = g_.upper_arm_m;
  for (int i = 0; i < 6; ++i) {
    const double c = std::cos(theta[i]), s = std::sin(theta[i]);
    const Vec3 elbow = s_[i] + lu * (c * a_[i] + Vec3(0.0, 0.0, s));
    r[i] = pose.rotation * c_[i];
    w[i] = pose.position_m + r[i] - elbow;
    t[i] = lu * (-s * a_[i] + Vec3(0.0, 0.0, c));
  }
}

KinematicsStatus HexaKinematics::forward(const JointVector& q, TaskPose& pose) noexcept {
  last_iterations_ = 0;
  if (!finite6(q)) return KinematicsStatus::kNonFinite;
  const HexaVector theta = q.head<6>();
  const double lu = g_.upper_arm_m, lf = g_.forearm_m;
  Vec3 elbow[6];
  for (int i = 0; i < 6; ++i) {
    elbow[i] = s_[i] + lu * (std::cos(theta[i]) * a_[i] + Vec3(0.0, 0.0, std::sin(theta[i])));
  }
  TaskPose x = warm_;
  HexaMatrix jx;
  HexaVector half_residual;
  Eigen::PartialPivLU<HexaMatrix> lu_solver;
  for (int it = 0; it <= g_.fk_max_iterations; ++it) {
    double worst_m = 0.0;
    for (int i = 0; i < 6; ++i) {
      const Vec3 r = x.rotation * c_[i];
      const Vec3 w = x.position_m + r - elbow[i];
      const double len = w.norm();
      worst_m = std::fmax(worst_m, std::abs(len - lf));
      half_residual[i] = 0.5 * (w.squaredNorm() - lf * lf);
      jx.block<1, 3>(i, 0) = w.transpose();
      jx.block<1, 3>(i, 3) = r.cross(w).transpose();
    }
    last_iterations_ = it;
    if (!std::isfinite(worst_m)) return KinematicsStatus::kNonFinite;
    if (worst_m <= g_.fk_tolerance_m) {
      // Other assemblies satisfy the same six constraints, among them one with the platform
      // above the base; this robot's platform hangs below it.
      if (x.position_m.z() >= 0.0) return KinematicsStatus::kNoConvergence;
      pose = x;
      warm_ = x;
      return KinematicsStatus::kOk;
    }
    if (it == g_.fk_max_iterations) break;
    lu_solver.compute(jx);
    if (std::abs(lu_solver.determinant()) < kParallelDetFloor * std::pow(lf, 6) * g_.platform_radius_m *
                                                g_.platform_radius_m * g_.platform_radius_m) {
      return KinematicsStatus::kSingular;
    }
    const HexaVector step = -lu_solver.solve(half_residual);
    // A step longer than a forearm has left the basin of the warm start.
    if (!step.allFinite() || step.head<3>().norm() > lf) return KinematicsStatus::kNoConvergence;
    x.position_m += step.head<3>();
    const Vec3 omega = step.tail<3>();
    const double angle = omega.norm();
    if (angle > 0.0) x.rotation = axis_rotation(omega / angle, std::sin(angle), std::cos(angle)) * x.rotation;
  }
  return KinematicsStatus::kNoConvergence;
}

KinematicsStatus HexaKinematics::maps(const TaskPose& pose, const HexaVector& theta, const HexaVector& theta_dot,
                                      HexaMatrix& j, HexaVector& jdot_qd) const noexcept {
  Vec3 w[6], r[6], t[6];
  arm_vectors(pose, theta, w, r, t);
  HexaMatrix jx;
  HexaVector jtheta;
  for (int i = 0; i < 6; ++i) {
    jx.block<1, 3>(i, 0) = w[i].transpose();
    jx.block<1, 3>(i, 3) = r[i].cross(w[i]).transpose();
    jtheta[i] = w[i].dot(t[i]);
  }
  const Eigen::PartialPivLU<HexaMatrix> lu_solver(jx);
  const double lf = g_.forearm_m, rp = g_.platform_radius_m;
  const double det = lu_solver.determinant();
  if (!std::isfinite(det) || std::abs(det) < kParallelDetFloor * std::pow(lf, 6) * rp * rp * rp) {
    j.setZero();
    jdot_qd.setZero();
    return std::isfinite(det) ? KinematicsStatus::kSingular : KinematicsStatus::kNonFinite;
  }
  j = lu_solver.solve(HexaMatrix(jtheta.asDiagonal()));
  const HexaVector twist = j * theta_dot;
  const Vec3 v = twist.head<3>(), omega = twist.tail<3>();
  HexaVector b;
  for (int i = 0; i < 6; ++i) {
    const Vec3 w_dot = v + omega.cross(r[i]) - t[i] * theta_dot[i];
    // ṫᵢ = −(elbowᵢ − shoulderᵢ) θ̇ᵢ
    const Vec3 t_dot = -g_.upper_arm_m * (std::cos(theta[i]) * a_[i] + Vec3(0.0, 0.0, std::sin(theta[i]))) * theta_dot[i];
    b[i] = w[i].dot(t_dot) * theta_dot[i] - w_dot.squaredNorm() - w[i].dot(omega.cross(omega.cross(r[i])));
  }
  jdot_qd = lu_solver.solve(b);
  return KinematicsStatus::kOk;
}

KinematicsStatus HexaKinematics::jacobian(const JointVector& q, TaskJacobian& j) noexcept {
  j.setZero(6, 6);
  TaskPose pose;
  KinematicsStatus s = forward(q, pose);
  if (s != KinematicsStatus::kOk) return s;
  HexaMatrix jm;
  HexaVector unused;
  s = maps(pose, q.head<6>(), HexaVector::Zero(), jm, unused);
  if (s == KinematicsStatus::kOk) j = jm;
  return s;
}

KinematicsStatus HexaKinematics::jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                                         TaskVector& jdot_qd) noexcept {
  jdot_qd.setZero(6);
  if (!finite6(qd)) return KinematicsStatus::kNonFinite;
  TaskPose pose;
  KinematicsStatus s = forward(q, pose);
  if (s != KinematicsStatus::kOk) return s;
  HexaMatrix jm;
  HexaVector b;
  s = maps(pose, q.head<6>(), qd.head<6>(), jm, b);
  if (s == KinematicsStatus::kOk) jdot_qd = b;
  return s;
}

KinematicsStatus HexaKinematics::inverse(const TaskPose& pose, const JointVector&, JointVector& q) noexcept {
  if (!pose.position_m.allFinite() || !pose.rotation.allFinite()) return KinematicsStatus::kNonFinite;
  HexaVector theta;
  for (int i = 0; i < 6; ++i) {
    const Vec3 d = pose.position_m + pose.rotation * c_[i] - s_[i];
    const ArmAngle arm = solve_arm_angle(d, a_[i], g_.upper_arm_m, g_.forearm_m);
    if (arm.status != KinematicsStatus::kOk) return arm.status;
    if (arm.theta_rad < g_.joint_min_rad || arm.theta_rad > g_.joint_max_rad) return KinematicsStatus::kOutsideLimits;
    theta[i] = arm.theta_rad;
  }
  q = theta;
  return KinematicsStatus::kOk;
}

SingularityMeasure HexaKinematics::singularity(const JointVector& q) noexcept {
  SingularityMeasure out;
  TaskPose pose;
  if (forward(q, pose) != KinematicsStatus::kOk) {
    out.singular = true;
    return out;
  }
  Vec3 w[6], r[6], t[6];
  arm_vectors(pose, q.head<6>(), w, r, t);
  HexaMatrix unit_rows;
  double serial = 1.0;
  for (int i = 0; i < 6; ++i) {
    const Vec3 wn = w[i].normalized();
    unit_rows.block<1, 3>(i, 0) = wn.transpose();
    unit_rows.block<1, 3>(i, 3) = (r[i].cross(wn) / g_.platform_radius_m).transpose();
    serial = std::fmin(serial, std::abs(wn.dot(t[i]) / g_.upper_arm_m));
  }
  const Eigen::JacobiSVD<HexaMatrix> svd(unit_rows);
  const HexaVector sv = svd.singularValues();
  out.inverse_condition = std::fmin(sv[0] > 0.0 ? sv[5] / sv[0] : 0.0, serial);
  out.singular = out.inverse_condition < g_.singularity_threshold;
  return out;
}

}  // namespace motion::control
