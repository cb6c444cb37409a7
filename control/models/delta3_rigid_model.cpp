#include "control/models/delta3_rigid_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>  // the fixed-size 3×3 inverse

namespace motion::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Delta3Inertia& checked(const Delta3Inertia& inertia) {
  const ParameterProblem problem = delta3_inertia_problem(inertia);
  if (problem) throw std::invalid_argument("delta3 inertia: " + problem.key + " " + problem.what);
  return inertia;
}

}  // namespace

Delta3RigidModel::Delta3RigidModel(const Delta3Geometry& geometry, const Delta3Inertia& inertia)
    : kin_(geometry),
      inertia_(checked(inertia)),
      arm_inertia_(inertia.arm_inertia_kgm2(geometry.upper_arm_m)),
      arm_moment_(inertia.arm_first_moment_kgm(geometry.upper_arm_m)),
      platform_kg_(inertia.platform_total_kg()) {
  m_work_.setZero(3, 3);
  c_work_.setZero(3, 3);
  g_work_.setZero(3);
  p_.setZero();
}

bool Delta3RigidModel::evaluate(const JointVector& q, const Vec3& theta_dot) noexcept {
  if (q.size() != 3 || !q.allFinite() || !theta_dot.allFinite()) {
    status_ = KinematicsStatus::kNonFinite;
    return false;
  }
  const Vec3 theta = q.head<3>();
  status_ = kin_.forward_position(theta, p_);
  if (status_ == KinematicsStatus::kOk) status_ = kin_.maps(p_, theta, theta_dot, maps_);
  return status_ == KinematicsStatus::kOk;
}

void Delta3RigidModel::mass_matrix(const JointVector& q, JointMatrix& m) noexcept {
  if (!evaluate(q, Vec3::Zero())) {
    m.setConstant(3, 3, kNaN);
    return;
  }
  m = platform_kg_ * (maps_.j.transpose() * maps_.j);
  m.diagonal().array() += arm_inertia_;
}

void Delta3RigidModel::coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept {
  if (qd.size() != 3 || !evaluate(q, qd.head<3>())) {
    c.setConstant(3, 3, kNaN);
    return;
  }
  c = platform_kg_ * (maps_.j.transpose() * maps_.jdot);
}

void Delta3RigidModel::gravity(const JointVector& q, JointVector& g) noexcept {
  if (!evaluate(q, Vec3::Zero())) {
    g.setConstant(3, kNaN);
    return;
  }
  const double grav = inertia_.gravity_m_s2;
  g = platform_kg_ * grav * maps_.j.row(2).transpose();
  for (int i = 0; i < 3; ++i) g[i] += arm_moment_ * grav * std::cos(q[i]);
}

KinematicsStatus Delta3RigidModel::inverse_dynamics_at(const Vec3& p, const Vec3& theta, const Vec3& theta_dot,
                                                       const Vec3& theta_ddot, Vec3& tau) const noexcept {
  Delta3Maps m;
  const KinematicsStatus s = kin_.maps(p, theta, theta_dot, m);
  if (s != KinematicsStatus::kOk) return s;
  const double grav = inertia_.gravity_m_s2;
  const Vec3 force = platform_kg_ * (m.j * theta_ddot + m.jdot_qd + Vec3(0.0, 0.0, grav));
  tau = m.j.transpose() * force;
  for (int i = 0; i < 3; ++i) tau[i] += arm_inertia_ * theta_ddot[i] + arm_moment_ * grav * std::cos(theta[i]);
  return KinematicsStatus::kOk;
}

KinematicsStatus Delta3RigidModel::inverse_dynamics_task(const Delta3Motion& motion, const Vec3& p_ddot,
                                                         Vec3& tau) const noexcept {
  const double grav = inertia_.gravity_m_s2;
  const Vec3 force = platform_kg_ * (p_ddot + Vec3(0.0, 0.0, grav));
  const Vec3 y = motion.jx.transpose().inverse() * force;  // J_x is not singular: inverse_motion checked
  if (!y.allFinite()) return KinematicsStatus::kSingular;
  for (int i = 0; i < 3; ++i) {
    tau[i] = arm_inertia_ * motion.theta_ddot[i] + arm_moment_ * grav * std::cos(motion.theta[i]) + motion.jtheta[i] * y[i];
  }
  return KinematicsStatus::kOk;
}

void Delta3RigidModel::inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                        JointVector& tau) noexcept {
  if (qd.size() != 3 || qdd.size() != 3 || !qdd.allFinite() || !evaluate(q, qd.head<3>())) {
    tau.setConstant(3, kNaN);
    return;
  }
  Vec3 out;
  status_ = inverse_dynamics_at(p_, q.head<3>(), qd.head<3>(), qdd.head<3>(), out);
  if (status_ != KinematicsStatus::kOk) {
    tau.setConstant(3, kNaN);
    return;
  }
  tau = out;
}

double Delta3RigidModel::energy(const JointVector& q, const JointVector& qd) noexcept {
  if (qd.size() != 3 || !evaluate(q, Vec3::Zero())) return kNaN;
  const Vec3 v = qd.head<3>();
  const Vec3 p_dot = maps_.j * v;
  const double grav = inertia_.gravity_m_s2;
  double e = 0.5 * arm_inertia_ * v.squaredNorm() + 0.5 * platform_kg_ * p_dot.squaredNorm() + platform_kg_ * grav * p_.z();
  for (int i = 0; i < 3; ++i) e += arm_moment_ * grav * std::sin(q[i]);
  return e;
}

}  // namespace motion::control
