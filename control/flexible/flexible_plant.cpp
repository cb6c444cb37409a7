#include "control/flexible/flexible_plant.hpp"

#include <cmath>
#include <stdexcept>

namespace motion::control {

FlexibleTwoLinkPlant::FlexibleTwoLinkPlant(const ElasticArmParams& params, double max_substep_s)
    : arm_(params), max_substep_s_(max_substep_s) {
  if (!(std::isfinite(max_substep_s) && max_substep_s > 0.0)) {
    throw std::invalid_argument("flexible plant: max substep must be finite and > 0");
  }
  theta_out_.setZero(2);
  theta_d_out_.setZero(2);
  reset_link(Vec2::Zero(), Vec2::Zero());
}

void FlexibleTwoLinkPlant::reset(const JointVector& theta, const JointVector& theta_d) noexcept {
  const Vec2 th(theta[0], theta[1]);
  const Vec2 thd(theta_d[0], theta_d[1]);
  set_state(arm_.equilibrium_link(th), thd, th, thd);
}

void FlexibleTwoLinkPlant::reset_link(const Vec2& q, const Vec2& qd) noexcept {
  set_state(q, qd, arm_.equilibrium_motor(q), qd);
}

void FlexibleTwoLinkPlant::set_state(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d) noexcept {
  q_ = q;
  qd_ = qd;
  theta_ = theta;
  theta_d_ = theta_d;
  publish();
}

void FlexibleTwoLinkPlant::publish() noexcept {
  theta_out_[0] = theta_[0];
  theta_out_[1] = theta_[1];
  theta_d_out_[0] = theta_d_[0];
  theta_d_out_[1] = theta_d_[1];
}

FlexibleTwoLinkPlant::State FlexibleTwoLinkPlant::derivative(const State& x, const Vec2& tau) const noexcept {
  Vec2 qdd;
  Vec2 thdd;
  arm_.accelerations(x.segment<2>(0), x.segment<2>(2), x.segment<2>(4), x.segment<2>(6), tau, qdd, thdd);
  State dx;
  dx << x.segment<2>(2), qdd, x.segment<2>(6), thdd;
  return dx;
}

void FlexibleTwoLinkPlant::rk4(double h, const Vec2& tau) noexcept {
  State x;
  x << q_, qd_, theta_, theta_d_;
  const State k1 = derivative(x, tau);
  const State k2 = derivative(x + 0.5 * h * k1, tau);
  const State k3 = derivative(x + 0.5 * h * k2, tau);
  const State k4 = derivative(x + h * k3, tau);
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  q_ = x.segment<2>(0);
  qd_ = x.segment<2>(2);
  theta_ = x.segment<2>(4);
  theta_d_ = x.segment<2>(6);
}

void FlexibleTwoLinkPlant::step(double dt_s, const JointVector& tau_nm) noexcept {
  if (!(dt_s > 0.0)) return;
  const Vec2 tau(tau_nm[0], tau_nm[1]);
  const int n = static_cast<int>(std::ceil(dt_s / max_substep_s_ - 1e-9));
  const int substeps = n < 1 ? 1 : n;
  const double h = dt_s / substeps;
  for (int s = 0; s < substeps; ++s) rk4(h, tau);
  publish();
}

}  // namespace motion::control
