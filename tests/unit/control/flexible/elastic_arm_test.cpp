// The elastic arm's analytic time derivatives (Appendix A, from the Lagrangian model) against
// central finite differences along smooth motions, and the link derivatives q̈ … q⁽⁴⁾ implied by
// the plant state against differences of the integrated plant itself.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/flexible/elastic_arm.hpp"
#include "control/flexible/flexible_plant.hpp"

namespace motion::control {
namespace {

// A smooth test motion with closed-form derivatives: q_i(t) = A_i sin(w_i t + p_i) + b_i t.
struct Motion {
  Vec2 a, w, p, b;
  Vec2 q(double t) const { return {a[0] * std::sin(w[0] * t + p[0]) + b[0] * t, a[1] * std::sin(w[1] * t + p[1]) + b[1] * t}; }
  Vec2 d(double t, int order) const {
    Vec2 out;
    for (int i = 0; i < 2; ++i) {
      const double ph = w[i] * t + p[i] + order * M_PI / 2.0;
      out[i] = a[i] * std::pow(w[i], order) * std::sin(ph) + (order == 1 ? b[i] : 0.0);
    }
    return out;
  }
};

Motion random_motion(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion m;
  m.a = {1.5 * u(rng), 1.5 * u(rng)};
  m.w = {1.0 + std::abs(3.0 * u(rng)), 1.0 + std::abs(3.0 * u(rng))};
  m.p = {3.0 * u(rng), 3.0 * u(rng)};
  m.b = {u(rng), u(rng)};
  return m;
}

// Relative-to-scale comparison: central differences with h = 1e-5 are good to ~1e-8 here.
void expect_close(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric, double scale) {
  EXPECT_LE((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + scale)) << "analytic\n"
                                                                             << analytic << "\nnumeric\n"
                                                                             << numeric;
}

TEST(ElasticArm, InertiaCoriolisGravityDerivativesMatchFiniteDifferences) {
  ElasticArm arm;
  std::mt19937 rng(42);
  const double h = 1e-5;
  for (int trial = 0; trial < 200; ++trial) {
    const Motion m = random_motion(rng);
    const double t = 0.7;
    const Vec2 q = m.q(t), qd = m.d(t, 1), qdd = m.d(t, 2), q3 = m.d(t, 3);
    auto at = [&](double s) { return m.q(s); };
    auto vel = [&](double s) { return m.d(s, 1); };
    auto acc = [&](double s) { return m.d(s, 2); };

    const Mat2 bd = (arm.inertia(at(t + h)) - arm.inertia(at(t - h))) / (2 * h);
    expect_close(arm.inertia_dot(q, qd), bd, 1.0);
    const Mat2 bdd = (arm.inertia_dot(at(t + h), vel(t + h)) - arm.inertia_dot(at(t - h), vel(t - h))) / (2 * h);
    expect_close(arm.inertia_ddot(q, qd, qdd), bdd, 10.0);

    const Mat2 cmd = (arm.coriolis_matrix(at(t + h), vel(t + h)) - arm.coriolis_matrix(at(t - h), vel(t - h))) / (2 * h);
    expect_close(arm.coriolis_matrix_dot(q, qd, qdd), cmd, 10.0);
    const Mat2 cmdd = (arm.coriolis_matrix_dot(at(t + h), vel(t + h), acc(t + h)) -
                       arm.coriolis_matrix_dot(at(t - h), vel(t - h), acc(t - h))) / (2 * h);
    expect_close(arm.coriolis_matrix_ddot(q, qd, qdd, q3), cmdd, 100.0);

    const Vec2 cd = (arm.coriolis(at(t + h), vel(t + h)) - arm.coriolis(at(t - h), vel(t - h))) / (2 * h);
    expect_close(arm.coriolis_dot(q, qd, qdd), cd, 10.0);
    const Vec2 cdd = (arm.coriolis_dot(at(t + h), vel(t + h), acc(t + h)) -
                      arm.coriolis_dot(at(t - h), vel(t - h), acc(t - h))) / (2 * h);
    expect_close(arm.coriolis_ddot(q, qd, qdd, q3), cdd, 100.0);

    const Vec2 gd = (arm.gravity(at(t + h)) - arm.gravity(at(t - h))) / (2 * h);
    expect_close(arm.gravity_dot(q, qd), gd, 40.0);
    const Vec2 gdd = (arm.gravity_dot(at(t + h), vel(t + h)) - arm.gravity_dot(at(t - h), vel(t - h))) / (2 * h);
    expect_close(arm.gravity_ddot(q, qd, qdd), gdd, 400.0);

    // G is the gradient of the potential.
    Vec2 grad;
    for (int i = 0; i < 2; ++i) {
      Vec2 e = Vec2::Zero();
      e[i] = h;
      grad[i] = (arm.potential(q + e) - arm.potential(q - e)) / (2 * h);
    }
    expect_close(arm.gravity(q), grad, 40.0);
  }
}

TEST(ElasticArm, InertiaDotMinusTwoCoriolisIsSkewSymmetric) {
  ElasticArm arm;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 500; ++trial) {
    Vec2 q, qd;
    q << u(rng), u(rng);  // the comma operator draws in order; a constructor's arguments do not
    qd << u(rng), u(rng);
    const Mat2 n = arm.inertia_dot(q, qd) - 2.0 * arm.coriolis_matrix(q, qd);
    EXPECT_NEAR((n + n.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }
}

// The link derivatives from the state must be the time derivatives of the simulated link.
// Central differences err by ~(ω h)²/6 relative, ω the fastest elastic mode; h follows it.
void expect_relative(const Vec2& analytic, const Vec2& numeric) {
  const double scale = std::max(1.0, analytic.cwiseAbs().maxCoeff());
  EXPECT_LE((analytic - numeric).cwiseAbs().maxCoeff(), 1e-4 * scale) << "analytic " << analytic.transpose()
                                                                      << " numeric " << numeric.transpose();
}

TEST(ElasticArm, LinkDerivativesFromStateMatchTheIntegratedPlant) {
  for (double k : {200.0, 1000.0, 10000.0}) {
    ElasticArmParams p;
    p.k1 = p.k2 = k;
    const double h = 1e-4 * std::sqrt(200.0 / k);
    FlexibleTwoLinkPlant plant(p, h / 50.0);
    const ElasticArm& arm = plant.model();
    std::mt19937 rng(static_cast<unsigned>(k));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec2 q0, defl, qd0, theta_d0;  // drawn in order (<< sequences them; arguments would not be)
    q0 << u(rng), u(rng);
    defl << 0.05 * u(rng), 0.05 * u(rng);
    qd0 << u(rng), u(rng);
    theta_d0 << u(rng), u(rng);
    plant.set_state(q0, qd0, q0 + defl, theta_d0);
    JointVector tau(2);
    tau << 30.0 * u(rng), 2.0 * u(rng);
    const Vec2 tau2(tau[0], tau[1]);
    LinkDerivatives d[5];  // five samples h apart under constant torque
    for (auto& di : d) {
      di = arm.link_derivatives(plant.link_position(), plant.link_velocity(), plant.motor_position(),
                                plant.motor_velocity(), tau2);
      plant.step(h, tau);
    }
    SCOPED_TRACE(k);
    expect_relative(d[2].qd, (d[3].q - d[1].q) / (2 * h));
    expect_relative(d[2].qdd, (d[3].qd - d[1].qd) / (2 * h));
    expect_relative(d[2].q3, (d[3].qdd - d[1].qdd) / (2 * h));
    expect_relative(d[2].q4, (d[3].q3 - d[1].q3) / (2 * h));
    // q⁽⁴⁾ also against the second difference of q̈ (another stencil).
    expect_relative(d[2].q4, (d[4].qdd - 2.0 * d[2].qdd + d[0].qdd) / (4 * h * h));
  }
}

}  // namespace
}  // namespace motion::control
