#include "tools/bench/delta3_reference.hpp"

#include <cmath>

namespace motion::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 1e-6;  // central-difference step (rad)

Eigen::Vector3d radial(int arm) {
  const double phi = 2.0 * kPi * arm / 3.0;
  return {std::cos(phi), std::sin(phi), 0.0};
}

}  // namespace

PlainDelta3::PlainDelta3(const control::Delta3Geometry& geometry, const control::Delta3Inertia& inertia)
    : g_(geometry), m_(inertia) {}

bool PlainDelta3::arm_ik(int arm, const Eigen::Vector3d& p, double& theta) const {
  const Eigen::Vector3d u = radial(arm);
  const Eigen::Vector3d joint = p + g_.platform_radius_m * u;
  const Eigen::Vector3d normal(-u.y(), u.x(), 0.0);
  const double off = joint.dot(normal);
  const double r2 = g_.forearm_m * g_.forearm_m - off * off;
  if (r2 < 0.0) return false;
  const double dx = joint.dot(u) - g_.base_radius_m, dz = joint.z(), d = std::hypot(dx, dz);
  const double ra = g_.upper_arm_m, rb = std::sqrt(r2);
  if (d > ra + rb || d < std::abs(ra - rb) || d == 0.0) return false;
  const double along = (ra * ra - rb * rb + d * d) / (2.0 * d);
  const double h = std::sqrt(std::fmax(0.0, ra * ra - along * along));
  const double mx = along * dx / d, mz = along * dz / d;
  const double x1 = mx + h * dz / d, z1 = mz - h * dx / d, x2 = mx - h * dz / d, z2 = mz + h * dx / d;
  theta = x1 > x2 ? std::atan2(z1, x1) : std::atan2(z2, x2);
  return true;
}

bool PlainDelta3::ik(const Eigen::VectorXd& p, Eigen::VectorXd& theta) const {
  theta.resize(3);
  for (int i = 0; i < 3; ++i) {
    if (!arm_ik(i, p.head<3>(), theta[i])) return false;
  }
  return true;
}

bool PlainDelta3::fk(const Eigen::VectorXd& theta, Eigen::VectorXd& p) const {
  Eigen::MatrixXd c(3, 3);  // sphere centres, one per row
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = radial(i);
    c.row(i) = ((g_.base_radius_m - g_.platform_radius_m + g_.upper_arm_m * std::cos(theta[i])) * u +
                Eigen::Vector3d(0.0, 0.0, g_.upper_arm_m * std::sin(theta[i])))
                   .transpose();
  }
  // |p − cᵢ|² = L² for all i: the differences are two planes, A p = b.
  Eigen::MatrixXd a(2, 3);
  Eigen::VectorXd b(2);
  for (int k = 0; k < 2; ++k) {
    a.row(k) = 2.0 * (c.row(k + 1) - c.row(0));
    b[k] = c.row(k + 1).squaredNorm() - c.row(0).squaredNorm();
  }
  const Eigen::VectorXd particular = a.transpose() * (a * a.transpose()).inverse() * b;
  const Eigen::Vector3d dir = Eigen::Vector3d(a.row(0).transpose()).cross(Eigen::Vector3d(a.row(1).transpose())).normalized();
  // |particular + s dir − c₀|² = L², a quadratic in s; the lower root.
  const Eigen::Vector3d off = particular - c.row(0).transpose();
  const double bq = off.dot(dir), cq = off.squaredNorm() - g_.forearm_m * g_.forearm_m;
  const double disc = bq * bq - cq;
  if (disc < 0.0) return false;
  const double s1 = -bq + std::sqrt(disc), s2 = -bq - std::sqrt(disc);
  const Eigen::Vector3d p1 = particular + s1 * dir, p2 = particular + s2 * dir;
  p = p1.z() < p2.z() ? p1 : p2;
  return true;
}

Eigen::MatrixXd PlainDelta3::jacobian(const Eigen::VectorXd& theta) const {
  Eigen::MatrixXd j(3, 3);
  Eigen::VectorXd a, b;
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd tp = theta, tm = theta;
    tp[c] += kStep;
    tm[c] -= kStep;
    fk(tp, a);
    fk(tm, b);
    j.col(c) = (a - b) / (2.0 * kStep);
  }
  return j;
}

bool PlainDelta3::cycle(const Eigen::VectorXd& p, const Eigen::VectorXd& pd, const Eigen::VectorXd& pdd,
                        Eigen::VectorXd& theta, Eigen::VectorXd& tau) const {
  if (!ik(p, theta)) return false;
  const Eigen::MatrixXd j = jacobian(theta);
  const Eigen::MatrixXd j_inv = j.inverse();
  const Eigen::VectorXd theta_dot = j_inv * pd;
  const double h = 1e-5;
  const Eigen::VectorXd jdot_qd = (jacobian(theta + h * theta_dot) - jacobian(theta - h * theta_dot)) / (2.0 * h) * theta_dot;
  const Eigen::VectorXd theta_ddot = j_inv * (pdd - jdot_qd);
  const double lu = g_.upper_arm_m, grav = m_.gravity_m_s2, mp = m_.platform_total_kg();
  const Eigen::MatrixXd mass = m_.arm_inertia_kgm2(lu) * Eigen::MatrixXd::Identity(3, 3) + mp * j.transpose() * j;
  Eigen::VectorXd g = mp * grav * j.row(2).transpose();
  for (int i = 0; i < 3; ++i) g[i] += m_.arm_first_moment_kgm(lu) * grav * std::cos(theta[i]);
  tau = mass * theta_ddot + mp * j.transpose() * jdot_qd + g;
  return true;
}

}  // namespace motion::bench
