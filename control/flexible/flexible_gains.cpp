#include "control/flexible/flexible_gains.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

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

double motor_pd_decay_rate(const JointNominal& n, double kp, double kd) {
  const double a4 = n.j * n.b;
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  companion(0, 0) = -n.b * kd / a4;
  companion(0, 1) = -(n.b * (kp + n.k) + n.j * n.k) / a4;
  companion(0, 2) = -n.k * kd / a4;
  companion(0, 3) = -n.k * kp / a4;
  companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
  const Eigen::Vector4cd roots = companion.eigenvalues();
  double rate = 1e300;
  for (int r = 0; r < 4; ++r) rate = std::min(rate, -roots[r].real());
  return rate;
}

namespace {

using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec5 = Eigen::Matrix<double, 5, 1>;

// The linearised joint sampled with a zero-order hold. Continuous error coordinates
// z = (θ − q_d, θ̇, q − q_d, q̇, v): the reference velocity v = q̇_d is white noise through
// v̇ = ω_r (w − v); the motor torque u enters θ̈. Discretised exactly (Van Loan) at T:
// z⁺ = Φ z + Γ u + w_d with cov(w_d) = Q_d.
struct SampledJoint {
  Mat5 phi;
  Vec5 gamma;
  Mat5 qd;
};

SampledJoint sample_joint(const JointNominal& n, double wr, double period) {
  Mat5 a = Mat5::Zero();
  a(0, 1) = 1.0;
  a(0, 4) = -1.0;
  a(1, 0) = -n.k / n.j;
  a(1, 2) = n.k / n.j;
  a(2, 3) = 1.0;
  a(2, 4) = -1.0;
  a(3, 0) = n.k / n.b;
  a(3, 2) = -n.k / n.b;
  a(4, 4) = -wr;
  Vec5 bu = Vec5::Zero();
  bu[1] = 1.0 / n.j;
  Vec5 bw = Vec5::Zero();
  bw[4] = wr;
  SampledJoint s;
  Eigen::Matrix<double, 6, 6> mu = Eigen::Matrix<double, 6, 6>::Zero();
  mu.topLeftCorner<5, 5>() = a * period;
  mu.topRightCorner<5, 1>() = bu * period;
  const Eigen::Matrix<double, 6, 6> eu = mu.exp();
  s.phi = eu.topLeftCorner<5, 5>();
  s.gamma = eu.topRightCorner<5, 1>();
  Eigen::Matrix<double, 10, 10> mw = Eigen::Matrix<double, 10, 10>::Zero();
  mw.topLeftCorner<5, 5>() = -a * period;
  mw.topRightCorner<5, 5>() = bw * bw.transpose() * period;
  mw.bottomRightCorner<5, 5>() = a.transpose() * period;
  const Eigen::Matrix<double, 10, 10> ew = mw.exp();
  s.qd = ew.bottomRightCorner<5, 5>().transpose() * ew.topRightCorner<5, 5>();
  return s;
}

// Steady variance of e = q − q_d at the sampling instants under u = −Kp(θ − q_d) − Kd θ̇.
double sampled_h2(const SampledJoint& s, double kp, double kd) {
  Eigen::Matrix<double, 1, 5> f = Eigen::Matrix<double, 1, 5>::Zero();
  f[0] = kp;
  f[1] = kd;
  const Mat5 cl = s.phi - s.gamma * f;
  if (!(cl.eigenvalues().cwiseAbs().maxCoeff() < 1.0)) return std::numeric_limits<double>::infinity();
  // P = Φ P Φᵀ + Q as (I − Φ ⊗ Φ) vec(P) = vec(Q).
  Eigen::Matrix<double, 25, 25> l = Eigen::Matrix<double, 25, 25>::Identity();
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) l.block<5, 5>(5 * r, 5 * c) -= cl(r, c) * cl;
  }
  Eigen::Matrix<double, 25, 1> rhs;
  for (int c = 0; c < 5; ++c) rhs.segment<5>(5 * c) = s.qd.col(c);
  const Eigen::Matrix<double, 25, 1> p = l.partialPivLu().solve(rhs);
  const double var = p[5 * 2 + 2];
  return var > 0.0 ? std::sqrt(var) : std::numeric_limits<double>::infinity();
}

}  // namespace

double motor_pd_h2(const JointNominal& n, double kp, double kd, double reference_bandwidth_rad_s,
                   double control_period_s) {
  return sampled_h2(sample_joint(n, reference_bandwidth_rad_s, control_period_s), kp, kd);
}

MotorPdGains motor_pd_gains(const ElasticArm& arm, double control_period_s, double move_duration_s) {
  const double wr = 2.0 * M_PI / move_duration_s;
  MotorPdGains g;
  const auto nominal = nominal_joints(arm, control_period_s);
  for (int i = 0; i < 2; ++i) {
    const JointNominal& n = nominal[static_cast<std::size_t>(i)];
    // Log-grid around the natural scales kp ~ k, kd ~ sqrt(k j), refined around the best point.
    double log_kp = std::log(n.k);
    double log_kd = std::log(std::sqrt(n.k * n.j));
    double span = std::log(1e3);
    const SampledJoint sampled = sample_joint(n, wr, control_period_s);
    double best = sampled_h2(sampled, n.k, std::sqrt(n.k * n.j));
    for (int level = 0; level < 4; ++level) {
      const int steps = 40;
      double best_kp = log_kp;
      double best_kd = log_kd;
      for (int a = -steps; a <= steps; ++a) {
        for (int c = -steps; c <= steps; ++c) {
          const double lp = log_kp + span * a / steps;
          const double ld = log_kd + span * c / steps;
          const double h = sampled_h2(sampled, std::exp(lp), std::exp(ld));
          if (h < best) {
            best = h;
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
    g.h2[i] = best;
    g.decay_rate[i] = motor_pd_decay_rate(n, g.kp[i], g.kd[i]);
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
