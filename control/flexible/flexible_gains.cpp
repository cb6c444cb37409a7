#include "control/flexible/flexible_gains.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

namespace motion::control {

std::array<JointNominal, 2> nominal_joints(const ElasticArm& arm, double control_period_s) noexcept {
  const Mat2 b = arm.inertia(Vec2(0.0, -M_PI / 2.0));
  const double cap = 0.2 / control_period_s;
  std::array<JointNominal, 2> out{};
  for (int i = 0; i < 2; ++i) {
    JointNominal& n = out[static_cast<std::size_t>(i)];
    n.b = b(i, i);
    n.j = arm.rotor_inertia()(i, i);
    n.k = arm.stiffness()(i, i);
    n.omega = std::min(std::sqrt(n.k * (1.0 / n.b + 1.0 / n.j)), cap);
  }
  return out;
}

RigidCtcGains rigid_ctc_gains(const ElasticArm& arm, double control_period_s) noexcept {
  RigidCtcGains g;
  const auto n = nominal_joints(arm, control_period_s);
  for (int i = 0; i < 2; ++i) {
    const double w = n[static_cast<std::size_t>(i)].omega;
    g.kp[i] = w * w;
    g.kd[i] = 2.0 * w;
  }
  return g;
}

namespace {

// min(−Re p) over the roots of (j s² + kd s + kp + k)(b s² + k) − k².
double decay_rate(const JointNominal& n, double kp, double kd) {
  const double a4 = n.j * n.b;
  const double c3 = n.b * kd / a4;
  const double c2 = (n.b * (kp + n.k) + n.j * n.k) / a4;
  const double c1 = n.k * kd / a4;
  const double c0 = n.k * kp / a4;
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  companion(0, 0) = -c3;
  companion(0, 1) = -c2;
  companion(0, 2) = -c1;
  companion(0, 3) = -c0;
  companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
  const Eigen::Vector4cd roots = companion.eigenvalues();
  double rate = 1e300;
  for (int r = 0; r < 4; ++r) rate = std::min(rate, -roots[r].real());
  return rate;
}

}  // namespace

MotorPdGains motor_pd_gains(const ElasticArm& arm, double control_period_s) {
  MotorPdGains g;
  const auto nominal = nominal_joints(arm, control_period_s);
  for (int i = 0; i < 2; ++i) {
    const JointNominal& n = nominal[static_cast<std::size_t>(i)];
    // Search in log coordinates around the natural scales kp ~ k, kd ~ sqrt(k j), refining a
    // grid three times around the best point.
    double log_kp = std::log(n.k);
    double log_kd = std::log(std::sqrt(n.k * n.j));
    double span = std::log(1e3);
    double best = decay_rate(n, n.k, std::sqrt(n.k * n.j));
    for (int level = 0; level < 4; ++level) {
      const int steps = 40;
      double best_kp = log_kp;
      double best_kd = log_kd;
      for (int a = -steps; a <= steps; ++a) {
        for (int c = -steps; c <= steps; ++c) {
          const double lp = log_kp + span * a / steps;
          const double ld = log_kd + span * c / steps;
          const double r = decay_rate(n, std::exp(lp), std::exp(ld));
          if (r > best) {
            best = r;
            best_kp = lp;
            best_kd = ld;
          }
        }
      }
      log_kp = best_kp;
      log_kd = best_kd;
      span *= 4.0 / steps;
    }
    g.kp[i] = std::exp(log_kp);
    g.kd[i] = std::exp(log_kd);
    g.decay_rate[i] = best;
  }
  return g;
}

SpmGains spm_gains(const ElasticArm& arm, double control_period_s) noexcept {
  SpmGains g;
  const auto nominal = nominal_joints(arm, control_period_s);
  for (int i = 0; i < 2; ++i) {
    const JointNominal& n = nominal[static_cast<std::size_t>(i)];
    const double w = n.omega;
    g.kd_tau[i] = 4.0 * w * n.j / n.k;
    g.kp_tau[i] = (6.0 * w * w * n.j * n.b / n.k - (n.b + n.j)) / n.b;
    g.kd[i] = 2.0 * w / 3.0;
    g.kp[i] = w * w / 6.0;
  }
  return g;
}

PbaGains pba_gains(const ElasticArm& arm, double control_period_s) noexcept {
  PbaGains g;
  const auto nominal = nominal_joints(arm, control_period_s);
  for (int i = 0; i < 2; ++i) {
    const JointNominal& n = nominal[static_cast<std::size_t>(i)];
    const double w = n.omega;
    const double w2 = w * w;
    g.kd[i] = 3.0 * w;
    g.kp[i] = 2.5 * w2 - n.k / n.b;
    g.j_theta[i] = 4.0 * n.k * n.k / (n.b * w2 * w2);
    g.d_theta[i] = w * g.j_theta[i];
    g.k_theta[i] = 0.5 * w2 * g.j_theta[i] - n.k;
  }
  return g;
}

BcdGains bcd_gains(const ElasticArm& arm, double control_period_s) noexcept {
  BcdGains g;
  const auto nominal = nominal_joints(arm, control_period_s);
  for (int i = 0; i < 2; ++i) {
    const double w = nominal[static_cast<std::size_t>(i)].omega;
    g.c[i] = w;
    g.gamma[i] = w * w;
  }
  return g;
}

}  // namespace motion::control
