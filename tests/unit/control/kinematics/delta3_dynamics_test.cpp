// Delta-3 dynamics: the virtual-work model (b) against its Lagrangian invariants (power
// balance, M = Mᵀ > 0, Ṁ − 2C skew, g = ∇V), and the report's independent arms (a).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "control/models/delta3_rigid_model.hpp"
#include "control/models/one_link_arms.hpp"
#include "control/plants/delta3_plant.hpp"

namespace motion::control {
namespace {

/// θ(t) = θ₀ + Σₖ aₖ sin(ωₖ t + φₖ) per joint, with derivatives: smooth random motion that
/// stays inside the workspace.
struct Motion {
  explicit Motion(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> amp(0.05, 0.25), freq(1.0, 9.0), phase(0.0, 6.28);
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        a[i][k] = amp(rng);
        w[i][k] = freq(rng);
        f[i][k] = phase(rng);
      }
    }
  }
  JointVector q(double t) const { return eval(t, 0); }
  JointVector qd(double t) const { return eval(t, 1); }
  JointVector qdd(double t) const { return eval(t, 2); }
  JointVector eval(double t, int order) const {
    JointVector out = JointVector::Constant(3, order == 0 ? -0.55 : 0.0);
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double arg = w[i][k] * t + f[i][k];
        const double wk = w[i][k];
        out[i] += order == 0 ? a[i][k] * std::sin(arg) : order == 1 ? a[i][k] * wk * std::cos(arg)
                                                                   : -a[i][k] * wk * wk * std::sin(arg);
      }
    }
    return out;
  }
  double a[3][3], w[3][3], f[3][3];
};

Delta3Robot robot() {
  Delta3Robot r;
  r.joint_friction.viscous_nm_s = 0.1;
  r.joint_friction.coulomb_nm = 0.02;
  r.effort_limit_nm = 2.0;
  return r;
}

TEST(Delta3RigidModel, TorqueTimesVelocityIsTheRateOfEnergyPlusFrictionLosses) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  JointFriction friction;
  for (int i = 0; i < 3; ++i) friction.joint[i] = r.joint_friction;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Motion motion(seed);
    const double h = 1e-3;
    for (double t = 0.0; t < 2.0; t += 0.0137) {
      JointVector tau, loss;
      model.inverse_dynamics(motion.q(t), motion.qd(t), motion.qdd(t), tau);
      friction.torque(motion.qd(t), loss);
      const JointVector drive = tau + loss;  // what the motors supply
      const double power_in = drive.dot(motion.qd(t));
      const double losses = loss.dot(motion.qd(t));
      // dE/dt by the five-point stencil (error O(h⁴)).
      const auto energy = [&](double s) { return model.energy(motion.q(s), motion.qd(s)); };
      const double de_dt = (-energy(t + 2 * h) + 8 * energy(t + h) - 8 * energy(t - h) + energy(t - 2 * h)) / (12 * h);
      const double scale = std::fmax(1e-3, drive.cwiseProduct(motion.qd(t)).cwiseAbs().sum());
      EXPECT_NEAR(power_in, de_dt + losses, 1e-9 * scale) << "seed " << seed << " t " << t;
    }
  }
}

TEST(Delta3RigidModel, MassMatrixIsSymmetricPositiveDefinite) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> angle(-1.2, 0.6);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    JointVector q(3);
    q << angle(rng), angle(rng), angle(rng);
    JointMatrix m;
    model.mass_matrix(q, m);
    if (model.last_status() != KinematicsStatus::kOk) continue;
    EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(m.topLeftCorner<3, 3>());
    // Never below the arms' own inertia: the platform's m JᵀJ only adds.
    EXPECT_GE(eig.eigenvalues().minCoeff(), r.inertia.arm_inertia_kgm2(r.geometry.upper_arm_m) * (1.0 - 1e-12));
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Delta3RigidModel, MdotMinusTwoCIsSkewSymmetric) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> angle(-1.0, 0.4), rate(-4.0, 4.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 300; ++trial) {
    JointVector q(3), qd(3);
    q << angle(rng), angle(rng), angle(rng);
    qd << rate(rng), rate(rng), rate(rng);
    JointMatrix mp, mm, c;
    model.mass_matrix(q + h * qd, mp);
    model.mass_matrix(q - h * qd, mm);
    model.coriolis_matrix(q, qd, c);
    if (!mp.allFinite() || !mm.allFinite() || !c.allFinite()) continue;
    const Mat3 n = (mp - mm) / (2.0 * h) - 2.0 * c;
    EXPECT_LT((n + n.transpose()).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + c.norm())) << "trial " << trial;
  }
}

TEST(Delta3RigidModel, GravityIsTheGradientOfThePotential) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> angle(-1.0, 0.4);
  const double h = 1e-6;
  const JointVector rest = JointVector::Zero(3);
  for (int trial = 0; trial < 200; ++trial) {
    JointVector q(3);
    q << angle(rng), angle(rng), angle(rng);
    JointVector g;
    model.gravity(q, g);
    if (!g.allFinite()) continue;
    for (int i = 0; i < 3; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const double fd = (model.energy(qp, rest) - model.energy(qm, rest)) / (2.0 * h);
      EXPECT_NEAR(g[i], fd, 1e-8) << "trial " << trial << " joint " << i;
    }
  }
}

TEST(Delta3RigidModel, VirtualWorkEqualsTheMatrixForm) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  const Motion motion(7);
  for (double t = 0.0; t < 1.0; t += 0.05) {
    JointMatrix m, c;
    JointVector g, tau;
    model.mass_matrix(motion.q(t), m);
    model.coriolis_matrix(motion.q(t), motion.qd(t), c);
    model.gravity(motion.q(t), g);
    model.inverse_dynamics(motion.q(t), motion.qd(t), motion.qdd(t), tau);
    const JointVector matrix_form = m * motion.qdd(t) + c * motion.qd(t) + g;
    EXPECT_LT((tau - matrix_form).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + tau.norm()));
  }
}

TEST(Delta3RigidModel, WithoutPlatformAndForearmsItIsTheIndependentArms) {
  // Model (a) is model (b) with the platform and forearms massless: one closed form must
  // become the other.
  Delta3Robot r = robot();
  r.inertia.forearm_mass_kg = 0.0;
  r.inertia.platform_mass_kg = 0.0;
  Delta3RigidModel b(r.geometry, r.inertia);
  OneLinkArm arm;
  arm.inertia_kgm2 = r.inertia.upper_arm_inertia_kgm2;
  arm.mass_kg = r.inertia.upper_arm_mass_kg;
  arm.com_m = r.inertia.upper_arm_com_m;
  const OneLinkArm arms[3] = {arm, arm, arm};
  OneLinkArms a(arms, 3, r.inertia.gravity_m_s2);
  const Motion motion(9);
  for (double t = 0.0; t < 1.0; t += 0.1) {
    JointVector ta, tb;
    a.inverse_dynamics(motion.q(t), motion.qd(t), motion.qdd(t), ta);
    b.inverse_dynamics(motion.q(t), motion.qd(t), motion.qdd(t), tb);
    EXPECT_LT((ta - tb).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(a.energy(motion.q(t), motion.qd(t)), b.energy(motion.q(t), motion.qd(t)), 1e-14);
  }
}

TEST(Delta3RigidModel, UnassemblableJointsGiveNaNNotAWrongModel) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  JointVector q(3);
  q << 2.2, -2.64, -2.74;  // arms folded inwards: the forearms cannot meet
  JointVector tau;
  model.inverse_dynamics(q, JointVector::Zero(3), JointVector::Zero(3), tau);
  EXPECT_EQ(model.last_status(), KinematicsStatus::kUnreachable);
  EXPECT_FALSE(tau.allFinite());
}

TEST(Delta3RigidModel, TheTaskSpaceFormIsTheJointSpaceForm) {
  const Delta3Robot r = robot();
  Delta3RigidModel model(r.geometry, r.inertia);
  const Delta3Kinematics& kin = model.kinematics();
  const Motion motion(11);
  for (double t = 0.1; t < 1.0; t += 0.05) {
    // The platform's motion along θ(t): ṗ = J θ̇, p̈ = J θ̈ + J̇θ̇ (each checked against FK elsewhere).
    Vec3 p;
    ASSERT_EQ(kin.forward_position(motion.q(t).head<3>(), p), KinematicsStatus::kOk);
    Delta3Maps maps;
    ASSERT_EQ(kin.maps(p, motion.q(t).head<3>(), motion.qd(t).head<3>(), maps), KinematicsStatus::kOk);
    const Vec3 pd = maps.j * motion.qd(t).head<3>();
    const Vec3 pdd = maps.j * motion.qdd(t).head<3>() + maps.jdot_qd;
    Delta3Motion m;
    ASSERT_EQ(kin.inverse_motion(p, pd, pdd, m), KinematicsStatus::kOk);
    Vec3 tau_task;
    ASSERT_EQ(model.inverse_dynamics_task(m, pdd, tau_task), KinematicsStatus::kOk);
    JointVector tau;
    model.inverse_dynamics(motion.q(t), motion.qd(t), motion.qdd(t), tau);
    EXPECT_LT((tau_task - tau.head<3>()).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + tau.norm())) << "t " << t;
  }
}

TEST(OneLinkArms, ClosedFormAndPowerBalance) {
  const OneLinkArm arm{0.0015, 0.12, 0.11, 0.15};
  const OneLinkArm arms[3] = {arm, arm, arm};
  OneLinkArms model(arms, 3, 9.81);
  const Motion motion(4);
  const double h = 1e-3;
  for (double t = 0.0; t < 1.0; t += 0.03) {
    JointVector tau;
    model.inverse_dynamics(motion.q(t), motion.qd(t), motion.qdd(t), tau);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(tau[i], arm.inertia_kgm2 * motion.qdd(t)[i] + arm.mass_kg * 9.81 * arm.com_m * std::cos(motion.q(t)[i]),
                  1e-15);
    }
    const auto energy = [&](double s) { return model.energy(motion.q(s), motion.qd(s)); };
    const double de_dt = (-energy(t + 2 * h) + 8 * energy(t + h) - 8 * energy(t - h) + energy(t - 2 * h)) / (12 * h);
    EXPECT_NEAR(tau.dot(motion.qd(t)), de_dt, 1e-9 * std::fmax(1e-3, tau.cwiseProduct(motion.qd(t)).cwiseAbs().sum()));
  }
}

TEST(Delta3Plant, FreeMotionConservesEnergyWithoutFrictionAndLosesItWith) {
  Delta3Robot lossless = robot();
  lossless.joint_friction = FrictionParams{};
  Delta3Plant plant(lossless);
  JointVector q0(3), qd0(3);
  q0 << -0.5, -0.7, -0.4;
  qd0 << 2.0, -1.0, 0.5;
  plant.reset(q0, qd0);
  // Hold the arms against gravity with no torque: they swing; energy stays put.
  const double e0 = plant.energy();
  double drift = 0.0;
  for (int k = 0; k < 2000; ++k) {
    plant.step(1e-4, JointVector::Zero(3));
    drift = std::fmax(drift, std::abs(plant.energy() - e0));
  }
  EXPECT_LT(drift, 1e-7 * std::fmax(1.0, std::abs(e0)));
  Vec3 p;
  EXPECT_EQ(plant.tcp_position(p), KinematicsStatus::kOk);

  Delta3Plant lossy(robot());
  lossy.reset(q0, qd0);
  double previous = lossy.energy();
  for (int k = 0; k < 2000; ++k) {
    lossy.step(1e-4, JointVector::Zero(3));
    EXPECT_LE(lossy.energy(), previous + 1e-12);
    previous = lossy.energy();
  }
  EXPECT_LT(previous, e0);
}

}  // namespace
}  // namespace motion::control
