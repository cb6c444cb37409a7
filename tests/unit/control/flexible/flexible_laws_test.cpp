// The elastic-joint laws on the study's scenario: tracking on the stiff arm and the rigid law's
// loss of stability on the soft one, computed from runs; the gain rules against their closed
// forms; and the real nonlinear loop against the poles the rules place.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "control/flexible/flexible_gains.hpp"
#include "control/flexible/flexible_plant.hpp"
#include "control/flexible/flexible_reference.hpp"
#include "control/flexible/flexible_scenario.hpp"
#include "tests/unit/control/flexible/flexible_runs.hpp"

namespace motion::control {
namespace {

// Variance of each joint's reference over the same samples the MSE uses.
Vec2 trajectory_variance(const ScenarioConfig& cfg) {
  JointVector q0 = JointVector::Zero(2), q1(2);
  q1 << cfg.goal_rad[0], cfg.goal_rad[1];
  QuinticTrajectory traj;
  traj.plan(q0, q1, cfg.duration_s);
  const long n = std::lround(cfg.duration_s / cfg.control_period_s);
  Vec2 sum = Vec2::Zero(), sum_sq = Vec2::Zero();
  FlexibleReference r;
  for (long k = 0; k <= n; ++k) {
    sample_flexible_reference(traj, static_cast<double>(k) * cfg.control_period_s, r);
    sum += r.q;
    sum_sq += r.q.cwiseAbs2();
  }
  const double count = static_cast<double>(n + 1);
  return sum_sq / count - (sum / count).cwiseAbs2();
}


TEST(FlexibleLaws, EveryLawTracksTheStiffArm) {
  ScenarioConfig cfg;
  cfg.stiffness_nm_per_rad = 1e4;
  const Vec2 var = trajectory_variance(cfg);
  for (LawKind law : kFiveLaws) {
    const ScenarioResult r = run_scenario(law, cfg);
    SCOPED_TRACE(law_name(law));
    EXPECT_FALSE(r.diverged);
    // RMS error below ~3 % of the motion's own spread, on both joints.
    EXPECT_LT(r.mse[0], 1e-3 * var[0]);
    EXPECT_LT(r.mse[1], 1e-3 * var[1]);
    // What the law asks for, not what the clip lets through: on the stiff arm no law relies on
    // torque beyond the motors' limit, so the clip never acts.
    EXPECT_LE(r.max_demanded_torque_nm, cfg.torque_limit_nm);
    EXPECT_EQ(r.saturated_fraction, 0.0);
  }
}

TEST(FlexibleLaws, RigidComputedTorqueLosesStabilityOnTheSoftArm) {
  // Closing a rigid design on the link through a spring leaves the elastic mode undamped
  // (the s³ coefficient of its linearised loop is zero); at K = 200 it must blow up.
  const ScenarioResult soft = run(LawKind::kRigidCtc, 200.0);
  EXPECT_TRUE(soft.diverged);
  EXPECT_TRUE(run(LawKind::kRigidCtc, 1000.0).diverged);
  // On its way it asks for more than the motors give, and the clip acts: the demanded torque
  // and the saturated fraction see what the applied torque (never above the limit) hides.
  EXPECT_GT(soft.max_demanded_torque_nm, ScenarioConfig{}.torque_limit_nm);
  EXPECT_GT(soft.saturated_fraction, 0.0);
  EXPECT_LE(soft.max_torque_nm, ScenarioConfig{}.torque_limit_nm);
  // The elastic laws do not, at the same stiffness and torque limit.
  for (LawKind law : kFiveLaws) EXPECT_FALSE(run(law, 200.0).diverged) << law_name(law);
}

// ---- gain rules against their closed forms --------------------------------------------------

std::array<double, 5> quad_pole(double w) { return {1.0, 4 * w, 6 * w * w, 4 * w * w * w, w * w * w * w}; }

void expect_poly(const std::array<double, 5>& got, const std::array<double, 5>& want) {
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(got[i], want[i], 1e-9 * std::abs(want[i]) + 1e-9) << "coefficient " << i;
}

TEST(FlexibleGains, PbaAndSpmPlaceTheLinearisedPolesAtMinusOmega) {
  for (double k : {200.0, 1000.0, 10000.0}) {
    ElasticArmParams p;
    p.k1 = p.k2 = k;
    const ElasticArm arm(p);
    const auto n = nominal_joints(arm, 1e-3);
    const PbaGains pba = pba_gains(arm, 1e-3);
    const SpmGains spm = spm_gains(arm, 1e-3);
    for (int i = 0; i < 2; ++i) {
      const JointNominal& j = n[static_cast<std::size_t>(i)];
      // Pba: (s² + Kd s + Kp + k/b)(s² + c s + d) − k²/(b Jθ).
      const double a = pba.kd[i], b = pba.kp[i] + j.k / j.b;
      const double c = pba.d_theta[i] / pba.j_theta[i], d = (pba.k_theta[i] + j.k) / pba.j_theta[i];
      const double eps = j.k * j.k / (j.b * pba.j_theta[i]);
      expect_poly({1.0, a + c, b + d + a * c, a * d + b * c, b * d - eps}, quad_pole(j.omega));
      // Spm: s⁴ + (Dτ k/j) s³ + Λ (s² + Kd s + Kp), Λ = k (b + j + Kpτ b)/(j b).
      const double lam = j.k * (j.b + j.j + spm.kp_tau[i] * j.b) / (j.j * j.b);
      expect_poly({1.0, spm.kd_tau[i] * j.k / j.j, lam, lam * spm.kd[i], lam * spm.kp[i]}, quad_pole(j.omega));
    }
  }
}

// Continuous-time H2 of the same loop (continuous PD, no sampling), by its own Lyapunov solve:
// the sampled design must approach it as the period shrinks.
double continuous_h2(const JointNominal& n, double kp, double kd, double wr) {
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  Mat5 a = Mat5::Zero();
  a(0, 1) = 1.0;
  a(0, 4) = -1.0;
  a(1, 0) = -(kp + n.k) / n.j;
  a(1, 1) = -kd / n.j;
  a(1, 2) = n.k / n.j;
  a(2, 3) = 1.0;
  a(2, 4) = -1.0;
  a(3, 0) = n.k / n.b;
  a(3, 2) = -n.k / n.b;
  a(4, 4) = -wr;
  Eigen::Matrix<double, 5, 1> bw = Eigen::Matrix<double, 5, 1>::Zero();
  bw[4] = wr;
  Eigen::Matrix<double, 25, 25> l = Eigen::Matrix<double, 25, 25>::Zero();
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) l.block<5, 5>(5 * r, 5 * c) = (r == c ? 1.0 : 0.0) * a + a(r, c) * Mat5::Identity();
  const Mat5 q = bw * bw.transpose();
  Eigen::Matrix<double, 25, 1> rhs;
  for (int c = 0; c < 5; ++c) rhs.segment<5>(5 * c) = -q.col(c);
  const Eigen::Matrix<double, 25, 1> p = l.partialPivLu().solve(rhs);
  return std::sqrt(p[12]);
}

TEST(FlexibleGains, SampledH2ApproachesTheContinuousOneAsThePeriodShrinks) {
  ElasticArmParams p;
  p.k1 = p.k2 = 1000.0;
  const auto n = nominal_joints(ElasticArm(p), 1e-3);
  const double wr = 2.0 * M_PI / 5.0;
  for (int i = 0; i < 2; ++i) {
    const JointNominal& j = n[static_cast<std::size_t>(i)];
    const double kp = 2.0 * j.k, kd = std::sqrt(j.k * j.j);
    const double c = continuous_h2(j, kp, kd, wr);
    EXPECT_NEAR(motor_pd_h2(j, kp, kd, wr, 1e-6), c, 1e-3 * c);
    // A coarser hold adds lag, never removes it.
    EXPECT_GT(motor_pd_h2(j, kp, kd, wr, 2e-3), motor_pd_h2(j, kp, kd, wr, 1e-6));
  }
}

TEST(FlexibleGains, MotorPdGainsMinimiseTheSampledH2Norm) {
  for (double k : {200.0, 10000.0}) {
    ElasticArmParams p;
    p.k1 = p.k2 = k;
    const ElasticArm arm(p);
    const auto n = nominal_joints(arm, 1e-3);
    const MotorPdGains g = motor_pd_gains(arm, 1e-3, 5.0);
    const double wr = 2.0 * M_PI / 5.0;
    for (int i = 0; i < 2; ++i) {
      const JointNominal& j = n[static_cast<std::size_t>(i)];
      const double best = motor_pd_h2(j, g.kp[i], g.kd[i], wr, 1e-3);
      EXPECT_TRUE(std::isfinite(best));
      EXPECT_NEAR(best, g.h2[i], 1e-9 * best);
      EXPECT_GT(g.decay_rate[i], 0.0);
      for (double fp : {0.9, 1.0, 1.1}) {
        for (double fd : {0.9, 1.0, 1.1}) {
          EXPECT_GE(motor_pd_h2(j, fp * g.kp[i], fd * g.kd[i], wr, 1e-3), best * (1.0 - 1e-9));
        }
      }
    }
  }
}

// ---- the nonlinear loop decays as the placed poles say ------------------------------------

// A set-point 0.01 rad away from a resting arm; the slowest placed pole is −ω_min (Bcd: real
// part −ω_min). After ω_min t = 20 a quadruple pole leaves (1 + 20 + 200 + 1333) e^{−20} ≈ 3e-6
// of the initial error; the bound allows for the nonlinearity and the sampling.
TEST(FlexibleLaws, FullStateLawsDecayAtThePlacedRate) {
  for (LawKind law : {LawKind::kSpm, LawKind::kPba, LawKind::kBcd}) {
    ElasticArmParams p;
    p.k1 = p.k2 = 1000.0;
    FlexibleTwoLinkPlant plant(p);
    const ElasticArm& arm = plant.model();
    auto ctl = make_law(law, arm, 1e-3, 200.0);
    const auto n = nominal_joints(arm, 1e-3);
    const double w_min = std::min(n[0].omega, n[1].omega);
    FlexibleReference ref;
    ref.q = Vec2(0.3, -0.5);
    plant.reset_link(ref.q + Vec2(0.01, 0.01), Vec2::Zero());
    const long cycles = std::lround(20.0 / w_min / 1e-3);
    Vec2 tau = Vec2::Zero();
    JointVector tj(2);
    for (long c = 0; c < cycles; ++c) {
      FlexibleState x;
      const LinkDerivatives d = arm.link_derivatives(plant.link_position(), plant.link_velocity(),
                                                     plant.motor_position(), plant.motor_velocity(), tau);
      x.theta = plant.motor_position();
      x.theta_d = plant.motor_velocity();
      x.q = plant.link_position();
      x.qd = plant.link_velocity();
      x.qdd = d.qdd;
      x.q3 = d.q3;
      x.tau_el = plant.elastic_torque();
      x.tau_el_d = plant.elastic_torque_rate();
      ctl->update(ref, x, tau);
      tj << tau[0], tau[1];
      plant.step(1e-3, tj);
    }
    EXPECT_LT((plant.link_position() - ref.q).cwiseAbs().maxCoeff(), 1e-4 * 0.01) << law_name(law);
  }
}

}  // namespace
}  // namespace motion::control
