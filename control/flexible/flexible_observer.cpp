#include "control/flexible/flexible_observer.hpp"

#include <cmath>

namespace motion::control {

FlexibleObserver::FlexibleObserver(const ElasticArm& arm, std::uint32_t sensors, double period_s,
                                   double bandwidth_rad_s, int substeps) noexcept
    : arm_(arm), sensors_(sensors), period_(period_s), substeps_(substeps < 1 ? 1 : substeps) {
  const double lambda = std::exp(-bandwidth_rad_s * period_s);
  l1_ = 1.0 - lambda * lambda;
  l2_ = (1.0 - lambda) * (1.0 - lambda) / period_s;
}

void FlexibleObserver::reset(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d) noexcept {
  q_ = q;
  qd_ = qd;
  th_ = theta;
  thd_ = theta_d;
  last_tau_ = Vec2::Zero();
}

void FlexibleObserver::predict(const Vec2& tau) noexcept {
  last_tau_ = tau;
  using State = Eigen::Matrix<double, 8, 1>;
  auto f = [&](const State& x) {
    Vec2 qdd;
    Vec2 thdd;
    arm_.accelerations(x.segment<2>(0), x.segment<2>(2), x.segment<2>(4), x.segment<2>(6), tau, qdd, thdd);
    State dx;
    dx << x.segment<2>(2), qdd, x.segment<2>(6), thdd;
    return dx;
  };
  State x;
  x << q_, qd_, th_, thd_;
  const double h = period_ / substeps_;
  for (int s = 0; s < substeps_; ++s) {
    const State k1 = f(x);
    const State k2 = f(x + 0.5 * h * k1);
    const State k3 = f(x + 0.5 * h * k2);
    const State k4 = f(x + h * k3);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  q_ = x.segment<2>(0);
  qd_ = x.segment<2>(2);
  th_ = x.segment<2>(4);
  thd_ = x.segment<2>(6);
}

void FlexibleObserver::correct(const SensorReadings& r, FlexibleState& out) noexcept {
  const bool motor = (sensors_ & kMotorEncoder) != 0;
  const bool link = (sensors_ & kLinkEncoder) != 0;
  const bool torque = (sensors_ & kTorqueSensor) != 0;
  const Vec2 k_inv = arm_.stiffness().diagonal().cwiseInverse();
  bool have_theta = motor;
  bool have_q = link;
  Vec2 theta_m = r.motor;
  Vec2 q_m = r.link;
  if (torque && motor && !link) {
    q_m = r.motor - k_inv.cwiseProduct(r.torque);
    have_q = true;
  } else if (torque && link && !motor) {
    theta_m = r.link + k_inv.cwiseProduct(r.torque);
    have_theta = true;
  }
  if (have_theta) {
    const Vec2 nu = theta_m - th_;
    th_ += l1_ * nu;
    thd_ += l2_ * nu;
  }
  if (have_q) {
    const Vec2 nu = q_m - q_;
    q_ += l1_ * nu;
    qd_ += l2_ * nu;
  }
  fill(torque ? r.torque : arm_.stiffness() * (th_ - q_), out);
}

void FlexibleObserver::fill(const Vec2& tau_el, FlexibleState& out) const noexcept {
  out.theta = th_;
  out.theta_d = thd_;
  out.q = q_;
  out.qd = qd_;
  const LinkDerivatives d = arm_.link_derivatives(q_, qd_, th_, thd_, last_tau_);
  out.qdd = d.qdd;
  out.q3 = d.q3;
  out.tau_el = tau_el;
  out.tau_el_d = arm_.stiffness() * (thd_ - qd_);
}

}  // namespace motion::control
