#include "control/models/two_link_arm.hpp"

#include <cmath>

namespace motion::control {

TwoLinkArm::TwoLinkArm(const TwoLinkParams& params, bool include_rotors) noexcept
    : p_(params), jm1_(include_rotors ? params.jm1 : 0.0), jm2_(include_rotors ? params.jm2 : 0.0) {
  m_work_.setZero(2, 2);
  c_work_.setZero(2, 2);
  g_work_.setZero(2);
}

void TwoLinkArm::link_inertia(const JointVector& q, JointMatrix& b) const noexcept {
  const double c2 = std::cos(q[1]);
  const double a2 = p_.a2();
  const double a3 = p_.a3();
  b.resize(2, 2);
  b(0, 0) = p_.a1() + 2.0 * a3 * c2;
  b(0, 1) = a2 + a3 * c2;
  b(1, 0) = b(0, 1);
  b(1, 1) = a2;
}

void TwoLinkArm::mass_matrix(const JointVector& q, JointMatrix& m) noexcept {
  link_inertia(q, m);
  m(0, 0) += jm1_;
  m(1, 1) += jm2_;
}

void TwoLinkArm::coriolis_matrix(const JointVector& q, const JointVector& qd, JointMatrix& c) noexcept {
  const double h = p_.a3() * std::sin(q[1]);
  c.resize(2, 2);
  c(0, 0) = -h * qd[1];
  c(0, 1) = -h * (qd[0] + qd[1]);
  c(1, 0) = h * qd[0];
  c(1, 1) = 0.0;
}

void TwoLinkArm::gravity(const JointVector& q, JointVector& g) noexcept {
  const double c1 = std::cos(q[0]);
  const double c12 = std::cos(q[0] + q[1]);
  g.resize(2);
  g[0] = (p_.m1 * p_.d1 + (p_.mr2 + p_.m2) * p_.l1) * p_.gravity * c1 + p_.m2 * p_.d2 * p_.gravity * c12;
  g[1] = p_.m2 * p_.d2 * p_.gravity * c12;
}

void TwoLinkArm::inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd,
                                  JointVector& tau) noexcept {
  mass_matrix(q, m_work_);
  coriolis_matrix(q, qd, c_work_);
  gravity(q, g_work_);
  tau.resize(2);
  tau[0] = m_work_(0, 0) * qdd[0] + m_work_(0, 1) * qdd[1] + c_work_(0, 0) * qd[0] + c_work_(0, 1) * qd[1] + g_work_[0];
  tau[1] = m_work_(1, 0) * qdd[0] + m_work_(1, 1) * qdd[1] + c_work_(1, 0) * qd[0] + g_work_[1];
}

double TwoLinkArm::energy(const JointVector& q, const JointVector& qd) noexcept {
  mass_matrix(q, m_work_);
  const double kinetic = 0.5 * qd.dot(m_work_ * qd);
  const double potential =
      p_.gravity * ((p_.m1 * p_.d1 + (p_.mr2 + p_.m2) * p_.l1) * std::sin(q[0]) + p_.m2 * p_.d2 * std::sin(q[0] + q[1]));
  return kinetic + potential;
}

}  // namespace motion::control
