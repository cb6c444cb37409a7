#include "control/flexible/elastic_arm.hpp"

#include <cmath>
#include <stdexcept>

namespace motion::control {

namespace {

// B = B0 + a3 cos q2 · P: every q-dependent part of the inertia has the pattern P.
Mat2 pattern() noexcept {
  Mat2 p;
  p << 2.0, 1.0, 1.0, 0.0;
  return p;
}

// C(q, v) = a3 sin q2 · N(v), linear in the velocity argument.
Mat2 coriolis_pattern(const Vec2& v) noexcept {
  Mat2 n;
  n << -v[1], -(v[0] + v[1]), v[0], 0.0;
  return n;
}

}  // namespace

ElasticArm::ElasticArm(const ElasticArmParams& params) : p_(params) {
  if (!(std::isfinite(p_.k1) && std::isfinite(p_.k2) && p_.k1 > 0.0 && p_.k2 > 0.0)) {
    throw std::invalid_argument("elastic arm: joint stiffnesses must be finite and > 0");
  }
  if (!(p_.arm.jm1 > 0.0 && p_.arm.jm2 > 0.0)) {
    throw std::invalid_argument("elastic arm: rotor inertias must be > 0");
  }
  k_ = Vec2(p_.k1, p_.k2).asDiagonal();
  k_inv_ = Vec2(1.0 / p_.k1, 1.0 / p_.k2).asDiagonal();
  j_ = Vec2(p_.arm.jm1, p_.arm.jm2).asDiagonal();
  j_inv_ = Vec2(1.0 / p_.arm.jm1, 1.0 / p_.arm.jm2).asDiagonal();
  const TwoLinkParams& a = p_.arm;
  gamma1_ = (a.m1 * a.d1 + (a.mr2 + a.m2) * a.l1) * a.gravity;
  gamma2_ = a.m2 * a.d2 * a.gravity;
}

Mat2 ElasticArm::inertia(const Vec2& q) const noexcept {
  const TwoLinkParams& a = p_.arm;
  Mat2 b0;
  b0 << a.a1(), a.a2(), a.a2(), a.a2();
  return b0 + a.a3() * std::cos(q[1]) * pattern();
}

Mat2 ElasticArm::inertia_dot(const Vec2& q, const Vec2& qd) const noexcept {
  return -p_.arm.a3() * std::sin(q[1]) * qd[1] * pattern();
}

Mat2 ElasticArm::inertia_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept {
  return -p_.arm.a3() * (std::cos(q[1]) * qd[1] * qd[1] + std::sin(q[1]) * qdd[1]) * pattern();
}

Mat2 ElasticArm::coriolis_matrix(const Vec2& q, const Vec2& qd) const noexcept {
  return p_.arm.a3() * std::sin(q[1]) * coriolis_pattern(qd);
}

Mat2 ElasticArm::coriolis_matrix_dot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept {
  const double a3 = p_.arm.a3();
  const double h = a3 * std::sin(q[1]);
  const double hd = a3 * std::cos(q[1]) * qd[1];
  return hd * coriolis_pattern(qd) + h * coriolis_pattern(qdd);
}

Mat2 ElasticArm::coriolis_matrix_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd, const Vec2& q3) const noexcept {
  const double a3 = p_.arm.a3();
  const double s2 = std::sin(q[1]);
  const double c2 = std::cos(q[1]);
  const double h = a3 * s2;
  const double hd = a3 * c2 * qd[1];
  const double hdd = a3 * (-s2 * qd[1] * qd[1] + c2 * qdd[1]);
  return hdd * coriolis_pattern(qd) + 2.0 * hd * coriolis_pattern(qdd) + h * coriolis_pattern(q3);
}

Vec2 ElasticArm::coriolis(const Vec2& q, const Vec2& qd) const noexcept { return coriolis_matrix(q, qd) * qd; }

Vec2 ElasticArm::coriolis_dot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept {
  return coriolis_matrix_dot(q, qd, qdd) * qd + coriolis_matrix(q, qd) * qdd;
}

Vec2 ElasticArm::coriolis_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd, const Vec2& q3) const noexcept {
  return coriolis_matrix_ddot(q, qd, qdd, q3) * qd + 2.0 * coriolis_matrix_dot(q, qd, qdd) * qdd +
         coriolis_matrix(q, qd) * q3;
}

Vec2 ElasticArm::gravity(const Vec2& q) const noexcept {
  const double c12 = std::cos(q[0] + q[1]);
  return {gamma1_ * std::cos(q[0]) + gamma2_ * c12, gamma2_ * c12};
}

Vec2 ElasticArm::gravity_dot(const Vec2& q, const Vec2& qd) const noexcept {
  const double w = gamma2_ * std::sin(q[0] + q[1]) * (qd[0] + qd[1]);
  return {-gamma1_ * std::sin(q[0]) * qd[0] - w, -w};
}

Vec2 ElasticArm::gravity_ddot(const Vec2& q, const Vec2& qd, const Vec2& qdd) const noexcept {
  const double phi = q[0] + q[1];
  const double phid = qd[0] + qd[1];
  const double phidd = qdd[0] + qdd[1];
  const double w = gamma2_ * (std::cos(phi) * phid * phid + std::sin(phi) * phidd);
  return {-gamma1_ * (std::cos(q[0]) * qd[0] * qd[0] + std::sin(q[0]) * qdd[0]) - w, -w};
}

double ElasticArm::potential(const Vec2& q) const noexcept {
  return gamma1_ * std::sin(q[0]) + gamma2_ * std::sin(q[0] + q[1]);
}

void ElasticArm::accelerations(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d,
                               const Vec2& tau, Vec2& qdd, Vec2& theta_dd) const noexcept {
  (void)theta_d;
  const Vec2 elastic = k_ * (theta - q);
  qdd = inertia(q).inverse() * (elastic - coriolis(q, qd) - gravity(q));
  theta_dd = j_inv_ * (tau - elastic);
}

LinkDerivatives ElasticArm::link_derivatives(const Vec2& q, const Vec2& qd, const Vec2& theta,
                                             const Vec2& theta_d, const Vec2& tau) const noexcept {
  LinkDerivatives d;
  d.q = q;
  d.qd = qd;
  const Mat2 b_inv = inertia(q).inverse();
  const Mat2 bd = inertia_dot(q, qd);
  d.qdd = b_inv * (k_ * (theta - q) - coriolis(q, qd) - gravity(q));
  d.q3 = b_inv * (k_ * (theta_d - qd) - bd * d.qdd - coriolis_dot(q, qd, d.qdd) - gravity_dot(q, qd));
  const Vec2 theta_dd = j_inv_ * (tau - k_ * (theta - q));
  d.q4 = b_inv * (k_ * (theta_dd - d.qdd) - inertia_ddot(q, qd, d.qdd) * d.qdd - 2.0 * bd * d.q3 -
                  coriolis_ddot(q, qd, d.qdd, d.q3) - gravity_ddot(q, qd, d.qdd));
  return d;
}

Vec2 ElasticArm::equilibrium_motor(const Vec2& q) const noexcept { return q + k_inv_ * gravity(q); }

Vec2 ElasticArm::equilibrium_link(const Vec2& theta) const noexcept {
  Vec2 q = theta;
  for (int it = 0; it < 30; ++it) {
    const Vec2 f = gravity(q) + k_ * (q - theta);
    const double s1 = std::sin(q[0]);
    const double s12 = std::sin(q[0] + q[1]);
    Mat2 jac;
    jac << -gamma1_ * s1 - gamma2_ * s12, -gamma2_ * s12, -gamma2_ * s12, -gamma2_ * s12;
    jac += k_;
    const Vec2 dq = jac.inverse() * f;
    q -= dq;
    if (dq.cwiseAbs().maxCoeff() < 1e-15) break;
  }
  return q;
}

double ElasticArm::energy(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d) const noexcept {
  const Vec2 defl = theta - q;
  return 0.5 * qd.dot(inertia(q) * qd) + 0.5 * theta_d.dot(j_ * theta_d) + 0.5 * defl.dot(k_ * defl) +
         potential(q);
}

}  // namespace motion::control
