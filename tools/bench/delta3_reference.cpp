#include "tools/bench/delta3_reference.hpp"

#include <cmath>

namespace motion::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

bool PlainDelta3::cycle(const Eigen::VectorXd& p, const Eigen::VectorXd& pd, const Eigen::VectorXd& pdd,
                        PlainDelta3Cycle& out) const {
  if (!ik(p, out.theta)) return false;
  const double lu = g_.upper_arm_m;
  // Rows of the constraint Jacobians: J_x row i = wᵢᵀ, J_θ = diag(wᵢ·tᵢ), tᵢ = ∂elbowᵢ/∂θᵢ.
  Eigen::MatrixXd jx(3, 3), jtheta = Eigen::MatrixXd::Zero(3, 3);
  Eigen::MatrixXd w(3, 3), t(3, 3), lever(3, 3);  // one arm per column; lever = elbow − shoulder
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = radial(i);
    const double c = std::cos(out.theta[i]), s = std::sin(out.theta[i]);
    lever.col(i) = lu * (c * u + Eigen::Vector3d(0.0, 0.0, s));
    t.col(i) = lu * (-s * u + Eigen::Vector3d(0.0, 0.0, c));
    w.col(i) = p + g_.platform_radius_m * u - (g_.base_radius_m * u + lever.col(i));
    jx.row(i) = w.col(i).transpose();
    jtheta(i, i) = w.col(i).dot(t.col(i));
  }
  out.jacobian = jx.partialPivLu().solve(jtheta);
  out.theta_dot = out.jacobian.partialPivLu().solve(pd);
  // d²/dt² |wᵢ|² = 0 with ẇᵢ = ṗ − tᵢθ̇ᵢ and ṫᵢ = −leverᵢ θ̇ᵢ:
  // wᵢ·p̈ = wᵢ·tᵢ θ̈ᵢ + cᵢ, cᵢ = −|ẇᵢ|² − (wᵢ·leverᵢ) θ̇ᵢ², so J̇θ̇ = J_x⁻¹ c.
  Eigen::VectorXd c(3);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d w_dot = pd - t.col(i) * out.theta_dot[i];
    c[i] = -w_dot.squaredNorm() - w.col(i).dot(lever.col(i)) * out.theta_dot[i] * out.theta_dot[i];
  }
  const Eigen::VectorXd jdot_qd = jx.partialPivLu().solve(c);
  out.theta_ddot = out.jacobian.partialPivLu().solve(pdd - jdot_qd);
  const double grav = m_.gravity_m_s2, mp = m_.platform_total_kg();
  const Eigen::MatrixXd& j = out.jacobian;
  const Eigen::MatrixXd mass = m_.arm_inertia_kgm2(lu) * Eigen::MatrixXd::Identity(3, 3) + mp * j.transpose() * j;
  Eigen::VectorXd g = mp * grav * j.row(2).transpose();
  for (int i = 0; i < 3; ++i) g[i] += m_.arm_first_moment_kgm(lu) * grav * std::cos(out.theta[i]);
  out.tau = mass * out.theta_ddot + mp * j.transpose() * jdot_qd + g;
  return true;
}

}  // namespace motion::bench
