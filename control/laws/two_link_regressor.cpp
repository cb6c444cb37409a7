#include "control/laws/two_link_regressor.hpp"

#include <cmath>

namespace motion::control {

TwoLinkRegressor::TwoLinkRegressor(const TwoLinkParams& nominal, bool include_rotors) noexcept
    : p_(nominal), rotors_(include_rotors) {}

void TwoLinkRegressor::parameters_of(const TwoLinkParams& p, bool include_rotors, ParamVector& pi) noexcept {
  pi.resize(6);
  pi[0] = p.a1() + (include_rotors ? p.jm1 : 0.0);
  pi[1] = p.a2();
  pi[2] = p.a3();
  pi[3] = include_rotors ? p.jm2 : 0.0;
  pi[4] = (p.m1 * p.d1 + (p.mr2 + p.m2) * p.l1) * p.gravity;
  pi[5] = p.m2 * p.d2 * p.gravity;
}

void TwoLinkRegressor::nominal(ParamVector& pi) const noexcept { parameters_of(p_, rotors_, pi); }

void TwoLinkRegressor::compute(const JointVector& q, const JointVector& qd, const JointVector& v,
                               const JointVector& a, RegressorMatrix& y, JointVector& tau_known) noexcept {
  tau_known.setZero(2);
  const double c1 = std::cos(q[0]);
  const double c2 = std::cos(q[1]);
  const double s2 = std::sin(q[1]);
  const double c12 = std::cos(q[0] + q[1]);
  y.setZero(2, 6);
  y(0, 0) = a[0];
  y(0, 1) = a[1];
  y(0, 2) = c2 * (2.0 * a[0] + a[1]) - s2 * (qd[1] * v[0] + (qd[0] + qd[1]) * v[1]);
  y(0, 4) = c1;
  y(0, 5) = c12;
  y(1, 1) = a[0] + a[1];
  y(1, 2) = c2 * a[0] + s2 * qd[0] * v[0];
  y(1, 3) = a[1];
  y(1, 5) = c12;
}

}  // namespace motion::control
