#include "control/models/one_link_arms.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

OneLinkArms::OneLinkArms(const OneLinkArm* arms, Eigen::Index count, double gravity_m_s2)
    : n_(count), gravity_(gravity_m_s2) {
  if (count < 1 || count > kMaxJoints) {
    throw std::invalid_argument("one-link arms: 1.." + std::to_string(kMaxJoints) + " arms, got " + std::to_string(count));
  }
  if (!std::isfinite(gravity_m_s2) || gravity_m_s2 < 0.0) throw std::invalid_argument("one-link arms: gravity must be finite and >= 0");
  for (Eigen::Index i = 0; i < n_; ++i) {
    const OneLinkArm& a = arms[i];
    if (!std::isfinite(a.inertia_kgm2) || !std::isfinite(a.mass_kg) || !std::isfinite(a.com_m) ||
        !std::isfinite(a.viscous_nm_s) || a.inertia_kgm2 <= 0.0 || a.mass_kg < 0.0 || a.viscous_nm_s < 0.0) {
      throw std::invalid_argument("one-link arms: arm " + std::to_string(i) + " needs I > 0, m >= 0, B >= 0, all finite");
    }
    arms_[i] = a;
  }
  m_work_.setZero(n_, n_);
  c_work_.setZero(n_, n_);
  g_work_.setZero(n_);
}

void OneLinkArms::mass_matrix(const JointVector&, JointMatrix& m) noexcept {
  m.setZero(n_, n_);
  for (Eigen::Index i = 0; i < n_; ++i) m(i, i) = arms_[i].inertia_kgm2;
}

void OneLinkArms::coriolis_matrix(const JointVector&, const JointVector&, JointMatrix& c) noexcept { c.setZero(n_, n_); }

void OneLinkArms::gravity(const JointVector& q, JointVector& g) noexcept {
  g.resize(n_);
  for (Eigen::Index i = 0; i < n_; ++i) g[i] = arms_[i].mass_kg * gravity_ * arms_[i].com_m * std::cos(q[i]);
}

void OneLinkArms::inverse_dynamics(const JointVector& q, const JointVector&, const JointVector& qdd,
                                   JointVector& tau) noexcept {
  tau.resize(n_);
  for (Eigen::Index i = 0; i < n_; ++i) {
    tau[i] = arms_[i].inertia_kgm2 * qdd[i] + arms_[i].mass_kg * gravity_ * arms_[i].com_m * std::cos(q[i]);
  }
}

double OneLinkArms::energy(const JointVector& q, const JointVector& qd) noexcept {
  double e = 0.0;
  for (Eigen::Index i = 0; i < n_; ++i) {
    e += 0.5 * arms_[i].inertia_kgm2 * qd[i] * qd[i] + arms_[i].mass_kg * gravity_ * arms_[i].com_m * std::sin(q[i]);
  }
  return e;
}

}  // namespace motion::control
