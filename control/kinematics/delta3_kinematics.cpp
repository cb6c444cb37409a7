#include "control/kinematics/delta3_kinematics.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "control/kinematics/arm_angle.hpp"
#include "control/kinematics/three_spheres.hpp"

namespace motion::control {
namespace {

// |det J_x| / L_f³ below this: the forearm directions are coplanar to rounding, J undefined.
constexpr double kParallelDetFloor = 1e-10;

bool finite3(const JointVector& q) noexcept { return q.size() == 3 && q.allFinite(); }

}  // namespace

Delta3Kinematics::Delta3Kinematics(const Delta3Geometry& geometry) : g_(geometry) {
  const ParameterProblem problem = delta3_geometry_problem(g_);
  if (problem) throw std::invalid_argument("delta3 geometry: " + problem.key + " " + problem.what);
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i < 3; ++i) {
    const double phi = 2.0 * kPi * i / 3.0;
    u_[i] = Vec3(std::cos(phi), std::sin(phi), 0.0);
  }
}

Vec3 Delta3Kinematics::elbow(int arm, double theta) const noexcept {
  return (g_.base_radius_m + g_.upper_arm_m * std::cos(theta)) * u_[arm] +
         Vec3(0.0, 0.0, g_.upper_arm_m * std::sin(theta));
}

KinematicsStatus Delta3Kinematics::forward_position(const Vec3& theta, Vec3& p) const noexcept {
  if (!theta.allFinite()) return KinematicsStatus::kNonFinite;
  // Platform joint i lies on the sphere of radius L_f about elbowᵢ; shifting each sphere by
  // −R_p uᵢ makes all three spheres contain the platform centre p itself.
  Vec3 c[3];
  for (int i = 0; i < 3; ++i) c[i] = elbow(i, theta[i]) - g_.platform_radius_m * u_[i];
  return intersect_three_spheres(c[0], c[1], c[2], g_.forearm_m, p);
}

KinematicsStatus Delta3Kinematics::inverse_position(const Vec3& p, Vec3& theta) const noexcept {
  if (!p.allFinite()) return KinematicsStatus::kNonFinite;
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const Vec3 d = p + (g_.platform_radius_m - g_.base_radius_m) * u_[i];
    const ArmAngle arm = solve_arm_angle(d, u_[i], g_.upper_arm_m, g_.forearm_m);
    if (arm.status != KinematicsStatus::kOk) return arm.status;
    if (arm.theta_rad < g_.joint_min_rad || arm.theta_rad > g_.joint_max_rad) return KinematicsStatus::kOutsideLimits;
    out[i] = arm.theta_rad;
  }
  theta = out;
  return KinematicsStatus::kOk;
}

KinematicsStatus Delta3Kinematics::maps(const Vec3& p, const Vec3& theta, const Vec3& theta_dot,
                                        Delta3Maps& out) const noexcept {
  const double lu = g_.upper_arm_m;
  Vec3 w[3], t[3], e_rel[3];
  for (int i = 0; i < 3; ++i) {
    const double c = std::cos(theta[i]), s = std::sin(theta[i]);
    e_rel[i] = lu * (c * u_[i] + Vec3(0.0, 0.0, s));  // elbow − shoulder
    t[i] = lu * (-s * u_[i] + Vec3(0.0, 0.0, c));
    w[i] = p + (g_.platform_radius_m - g_.base_radius_m) * u_[i] - e_rel[i];
    out.jx.row(i) = w[i].transpose();
    out.jtheta[i] = w[i].dot(t[i]);
  }
  const double det = out.jx.determinant();
  const double lf = g_.forearm_m;
  out.det_normalized = det / (lf * lf * lf);
  if (!std::isfinite(det) || std::abs(out.det_normalized) < kParallelDetFloor) {
    out.j.setZero();
    out.jdot.setZero();
    out.jdot_qd.setZero();
    return std::isfinite(det) ? KinematicsStatus::kSingular : KinematicsStatus::kNonFinite;
  }
  const Mat3 jx_inv = out.jx.inverse();
  out.j = jx_inv * out.jtheta.asDiagonal();
  const Vec3 p_dot = out.j * theta_dot;
  Mat3 rhs;  // J̇_θ − J̇_x J
  for (int i = 0; i < 3; ++i) {
    const Vec3 w_dot = p_dot - t[i] * theta_dot[i];
    const Vec3 t_dot = -e_rel[i] * theta_dot[i];
    rhs.row(i) = -w_dot.transpose() * out.j;
    rhs(i, i) += w_dot.dot(t[i]) + w[i].dot(t_dot);
  }
  out.jdot = jx_inv * rhs;
  out.jdot_qd = out.jdot * theta_dot;
  return KinematicsStatus::kOk;
}

KinematicsStatus Delta3Kinematics::inverse_motion(const Vec3& p, const Vec3& p_dot, const Vec3& p_ddot,
                                                  Delta3Motion& out) const noexcept {
  if (!p.allFinite() || !p_dot.allFinite() || !p_ddot.allFinite()) return KinematicsStatus::kNonFinite;
  const double lu = g_.upper_arm_m;
  const double serial_floor = 1e-12 * lu * g_.forearm_m;
  for (int i = 0; i < 3; ++i) {
    const Vec3 d = p + (g_.platform_radius_m - g_.base_radius_m) * u_[i];
    const ArmAngle arm = solve_arm_angle(d, u_[i], lu, g_.forearm_m);
    if (arm.status != KinematicsStatus::kOk) return arm.status;
    if (arm.theta_rad < g_.joint_min_rad || arm.theta_rad > g_.joint_max_rad) return KinematicsStatus::kOutsideLimits;
    const double c = arm.cos_theta, sn = arm.sin_theta;
    const Vec3 e_rel = lu * (c * u_[i] + Vec3(0.0, 0.0, sn));
    const Vec3 t = lu * (-sn * u_[i] + Vec3(0.0, 0.0, c));
    const Vec3 w = d - e_rel;
    const double wt = w.dot(t);
    if (std::abs(wt) < serial_floor) return KinematicsStatus::kSingular;
    const double rate = w.dot(p_dot) / wt;
    const Vec3 w_dot = p_dot - t * rate;
    // w·ṫ θ̇ with ṫ = −(elbow − shoulder) θ̇.
    out.theta_ddot[i] = (w.dot(p_ddot) + w_dot.squaredNorm() + w.dot(e_rel) * rate * rate) / wt;
    out.theta_dot[i] = rate;
    out.theta[i] = arm.theta_rad;
    out.jx.row(i) = w.transpose();
    out.jtheta[i] = wt;
  }
  const double lf = g_.forearm_m;
  if (std::abs(out.jx.determinant()) < kParallelDetFloor * lf * lf * lf) return KinematicsStatus::kSingular;
  return KinematicsStatus::kOk;
}

double Delta3Kinematics::singularity_measure(const Vec3& p, const Vec3& theta) const noexcept {
  Mat3 unit_rows;
  double serial = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double c = std::cos(theta[i]), s = std::sin(theta[i]);
    const Vec3 t = -s * u_[i] + Vec3(0.0, 0.0, c);  // unit already
    const Vec3 w = p + (g_.platform_radius_m - g_.base_radius_m) * u_[i] - g_.upper_arm_m * (c * u_[i] + Vec3(0.0, 0.0, s));
    const double wn = w.norm();
    if (!(wn > 0.0)) return 0.0;
    unit_rows.row(i) = (w / wn).transpose();
    serial = std::fmin(serial, std::abs(unit_rows.row(i).dot(t)));
  }
  const Eigen::JacobiSVD<Mat3> svd(unit_rows);
  const Vec3 sv = svd.singularValues();
  const double parallel = sv[0] > 0.0 ? sv[2] / sv[0] : 0.0;
  return std::fmin(parallel, serial);
}

KinematicsStatus Delta3Kinematics::forward(const JointVector& q, TaskPose& pose) noexcept {
  if (!finite3(q)) return KinematicsStatus::kNonFinite;
  Vec3 p;
  const KinematicsStatus s = forward_position(q.head<3>(), p);
  if (s != KinematicsStatus::kOk) return s;
  pose.position_m = p;
  pose.rotation.setIdentity();
  return KinematicsStatus::kOk;
}

KinematicsStatus Delta3Kinematics::jacobian(const JointVector& q, TaskJacobian& j) noexcept {
  j.setZero(3, 3);
  if (!finite3(q)) return KinematicsStatus::kNonFinite;
  Vec3 p;
  const Vec3 theta = q.head<3>();
  KinematicsStatus s = forward_position(theta, p);
  if (s != KinematicsStatus::kOk) return s;
  Delta3Maps m;
  s = maps(p, theta, Vec3::Zero(), m);
  if (s == KinematicsStatus::kOk) j = m.j;
  return s;
}

KinematicsStatus Delta3Kinematics::jacobian_dot_times_qdot(const JointVector& q, const JointVector& qd,
                                                           TaskVector& jdot_qd) noexcept {
  jdot_qd.setZero(3);
  if (!finite3(q) || !finite3(qd)) return KinematicsStatus::kNonFinite;
  Vec3 p;
  const Vec3 theta = q.head<3>();
  KinematicsStatus s = forward_position(theta, p);
  if (s != KinematicsStatus::kOk) return s;
  Delta3Maps m;
  s = maps(p, theta, qd.head<3>(), m);
  if (s == KinematicsStatus::kOk) jdot_qd = m.jdot_qd;
  return s;
}

KinematicsStatus Delta3Kinematics::inverse(const TaskPose& pose, const JointVector&, JointVector& q) noexcept {
  Vec3 theta;
  const KinematicsStatus s = inverse_position(pose.position_m, theta);
  if (s == KinematicsStatus::kOk) q = theta;
  return s;
}

SingularityMeasure Delta3Kinematics::singularity(const JointVector& q) noexcept {
  SingularityMeasure out;
  Vec3 p;
  if (!finite3(q) || forward_position(q.head<3>(), p) != KinematicsStatus::kOk) {
    out.singular = true;
    return out;
  }
  out.inverse_condition = singularity_measure(p, q.head<3>());
  out.singular = out.inverse_condition < g_.singularity_threshold;
  return out;
}

}  // namespace motion::control
