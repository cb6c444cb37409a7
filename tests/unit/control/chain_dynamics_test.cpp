#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "chain_fixtures.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/coriolis.hpp"
#include "control/models/crba.hpp"
#include "control/models/gravity.hpp"
#include "control/models/kinematics.hpp"
#include "control/models/rnea.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {
namespace {

using test::random_vector;
using test::two_link_chain;

ChainModel ur5() { return load_urdf(std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf"); }

class TwoLinkClosedForm : public ::testing::TestWithParam<bool> {};

TEST_P(TwoLinkClosedForm, RneaMassCoriolisGravityMatchTheLagrangian) {
  const bool rotors = GetParam();
  TwoLinkArm arm(TwoLinkParams{}, rotors);
  ChainDynamics chain(two_link_chain(TwoLinkParams{}, rotors));
  std::mt19937_64 rng(11);
  JointMatrix m_ref, m, c_ref, c;
  JointVector g_ref, g, tau_ref, tau;
  for (int k = 0; k < 200; ++k) {
    const JointVector q = random_vector(rng, 2, 3.2);
    const JointVector qd = random_vector(rng, 2, 4.0);
    const JointVector qdd = random_vector(rng, 2, 10.0);
    arm.mass_matrix(q, m_ref);
    chain.mass_matrix(q, m);
    arm.coriolis_matrix(q, qd, c_ref);
    chain.coriolis_matrix(q, qd, c);
    arm.gravity(q, g_ref);
    chain.gravity(q, g);
    arm.inverse_dynamics(q, qd, qdd, tau_ref);
    chain.inverse_dynamics(q, qd, qdd, tau);
    EXPECT_LT((m - m_ref).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((c - c_ref).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((g - g_ref).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((tau - tau_ref).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(chain.energy(q, qd), arm.energy(q, qd), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Rotors, TwoLinkClosedForm, ::testing::Bool());

TEST(ChainDynamics, MassMatrixIsSymmetricPositiveDefiniteAndMatchesRneaColumns) {
  const ChainModel model = ur5();
  ChainData data(model);
  std::mt19937_64 rng(5);
  JointMatrix m;
  JointVector col, g;
  const JointVector zero = JointVector::Zero(6);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = random_vector(rng, 6, 3.2);
    crba(model, data, q, m);
    EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    // Independent second path: column j of M is RNEA(q, 0, e_j) without gravity.
    for (Eigen::Index j = 0; j < 6; ++j) {
      JointVector e = JointVector::Zero(6);
      e[j] = 1.0;
      rnea(model, data, q, zero, e, false, col);
      EXPECT_LT((col - m.col(j)).cwiseAbs().maxCoeff(), 1e-12);
    }
    rnea(model, data, q, zero, zero, true, col);
    gravity_torque(model, data, q, g);
    EXPECT_LT((col - g).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ChainDynamics, CoriolisTimesVelocityIsTheRneaBiasAndMdotMinus2CIsSkew) {
  const ChainModel model = ur5();
  ChainData data(model);
  std::mt19937_64 rng(7);
  JointMatrix c, m_plus, m_minus;
  JointVector bias;
  const JointVector zero = JointVector::Zero(6);
  for (int k = 0; k < 100; ++k) {
    const JointVector q = random_vector(rng, 6, 3.2);
    const JointVector qd = random_vector(rng, 6, 2.0);
    coriolis_matrix(model, data, q, qd, c);
    rnea(model, data, q, qd, zero, false, bias);
    EXPECT_LT((c * qd - bias).cwiseAbs().maxCoeff(), 1e-11);

    // Ṁ along q̇ by central differences (error O(h²) ≈ 1e-10 here).
    const double h = 1e-5;
    crba(model, data, q + h * qd, m_plus);
    crba(model, data, q - h * qd, m_minus);
    const JointMatrix m_dot = (m_plus - m_minus) / (2.0 * h);
    const JointMatrix n = m_dot - 2.0 * c;
    EXPECT_LT((n + n.transpose()).cwiseAbs().maxCoeff(), 1e-7);
    for (int t = 0; t < 5; ++t) {
      const JointVector x = random_vector(rng, 6, 1.0);
      EXPECT_NEAR(x.dot(n * x), 0.0, 1e-7);
    }
  }
}

TEST(ChainDynamics, CoriolisEqualsChristoffelSymbolsOfFiniteDifferencedMass) {
  const ChainModel model = ur5();
  ChainData data(model);
  std::mt19937_64 rng(8);
  JointMatrix c, mp, mm;
  for (int k = 0; k < 20; ++k) {
    const JointVector q = random_vector(rng, 6, 3.2);
    const JointVector qd = random_vector(rng, 6, 2.0);
    std::array<JointMatrix, 6> dm;  // ∂M/∂q_k
    const double h = 1e-5;
    for (Eigen::Index i = 0; i < 6; ++i) {
      JointVector dq = JointVector::Zero(6);
      dq[i] = h;
      crba(model, data, q + dq, mp);
      crba(model, data, q - dq, mm);
      dm[i] = (mp - mm) / (2.0 * h);
    }
    JointMatrix christoffel = JointMatrix::Zero(6, 6);
    for (Eigen::Index i = 0; i < 6; ++i) {
      for (Eigen::Index j = 0; j < 6; ++j) {
        for (Eigen::Index l = 0; l < 6; ++l) {
          christoffel(i, j) += 0.5 * (dm[l](i, j) + dm[j](i, l) - dm[i](j, l)) * qd[l];
        }
      }
    }
    coriolis_matrix(model, data, q, qd, c);
    EXPECT_LT((c - christoffel).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(ChainDynamics, RneaInvertsForwardDynamics) {
  ChainDynamics dyn(ur5());
  std::mt19937_64 rng(9);
  JointVector qdd, tau_back;
  for (int k = 0; k < 200; ++k) {
    const JointVector q = random_vector(rng, 6, 3.2);
    const JointVector qd = random_vector(rng, 6, 2.0);
    const JointVector tau = random_vector(rng, 6, 50.0);
    dyn.forward_dynamics(q, qd, tau, qdd);
    dyn.inverse_dynamics(q, qd, qdd, tau_back);
    EXPECT_LT((tau_back - tau).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(ChainDynamics, FreeMotionConservesEnergy) {
  ChainDynamics dyn(ur5());
  RigidPlant plant(dyn, JointFriction{});
  std::mt19937_64 rng(10);
  plant.reset(random_vector(rng, 6, 1.5), random_vector(rng, 6, 1.0));
  const double e0 = plant.energy();
  const JointVector zero = JointVector::Zero(6);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {  // 2 s at 0.1 ms
    plant.step(1e-4, zero);
    worst = std::max(worst, std::abs(plant.energy() - e0));
  }
  // RK4's drift at this step is far below 1e-6 of the energy scale; a wrong C or g is not.
  EXPECT_LT(worst, 1e-6 * std::max(1.0, std::abs(e0)));
}

TEST(ChainPlant, FollowsTheSamePathAsTheRigidPlantOnMCgAndConservesEnergy) {
  // Two forward-dynamics routes (CRBA + RNEA bias, versus M, C and g separately) under the same
  // torques and friction.
  JointFriction friction;
  for (auto& f : friction.joint) f = {0.5, 0.8, 0.1, 0.2, 0.02};
  const ChainModel model = ur5();
  ChainPlant chain_plant(model, friction);
  ChainDynamics dyn(model);
  RigidPlant rigid(dyn, friction);
  std::mt19937_64 rng(14);
  const JointVector q0 = random_vector(rng, 6, 1.5), v0 = random_vector(rng, 6, 1.0);
  chain_plant.reset(q0, v0);
  rigid.reset(q0, v0);
  for (int k = 0; k < 2000; ++k) {
    const JointVector tau = random_vector(rng, 6, 20.0);
    chain_plant.step(1e-3, tau);
    rigid.step(1e-3, tau);
  }
  EXPECT_LT((chain_plant.position() - rigid.position()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((chain_plant.velocity() - rigid.velocity()).cwiseAbs().maxCoeff(), 1e-9);

  ChainPlant free_plant(model, JointFriction{});
  free_plant.reset(q0, v0);
  const double e0 = free_plant.energy();
  for (int k = 0; k < 10000; ++k) free_plant.step(2e-4, JointVector::Zero(6));
  EXPECT_LT(std::abs(free_plant.energy() - e0), 1e-6 * std::max(1.0, std::abs(e0)));
}

TEST(ChainKinematics, JacobianMatchesFiniteDifferencesOfForwardKinematics) {
  const ChainModel model = ur5();
  ChainData data(model);
  std::mt19937_64 rng(12);
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints> j;
  const Vec3 tool(0.0, 0.0823, 0.0);
  for (int k = 0; k < 50; ++k) {
    const JointVector q = random_vector(rng, 6, 3.2);
    forward_kinematics(model, q, data);
    jacobian(model, data, tool, j);
    const Eigen::Isometry3d base = tip_pose(model, data, Eigen::Isometry3d(Eigen::Translation3d(tool)));
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < 6; ++i) {
      JointVector dq = q;
      dq[i] += h;
      forward_kinematics(model, dq, data);
      const Eigen::Isometry3d moved = tip_pose(model, data, Eigen::Isometry3d(Eigen::Translation3d(tool)));
      const Vec3 lin = (moved.translation() - base.translation()) / h;
      const Eigen::AngleAxisd rot(moved.linear() * base.linear().transpose());
      const Vec3 ang = rot.axis() * rot.angle() / h;
      EXPECT_LT((lin - j.col(i).head<3>()).norm(), 1e-5);
      EXPECT_LT((ang - j.col(i).tail<3>()).norm(), 1e-5);
    }
  }
}

TEST(ChainKinematics, PrismaticJointMovesAlongItsAxisAndCarriesMass) {
  // A vertical slide carrying a pendulum: M11 of the slide is the total mass.
  ChainJointSpec slide;
  slide.name = "slide";
  slide.link_name = "carriage";
  slide.type = JointType::kPrismatic;
  slide.axis = Vec3(0.0, 0.0, 2.0);  // normalised by the model
  slide.link.mass_kg = 3.0;
  slide.link.inertia_kgm2 = Mat3::Identity() * 0.01;
  ChainJointSpec pend;
  pend.name = "swing";
  pend.link_name = "bob";
  pend.axis = Vec3::UnitY();
  pend.link.mass_kg = 1.0;
  pend.link.com_m = Vec3(0.4, 0.0, 0.0);
  pend.link.inertia_kgm2 = Mat3::Identity() * 0.001;
  ChainDynamics dyn(ChainModel("slide", {slide, pend}, Vec3(0.0, 0.0, -9.81)));
  JointVector q(2), qd(2), g;
  q << 0.3, 0.0;
  qd << 0.0, 0.0;
  JointMatrix m;
  dyn.mass_matrix(q, m);
  EXPECT_NEAR(m(0, 0), 4.0, 1e-12);
  dyn.gravity(q, g);
  EXPECT_NEAR(g[0], 4.0 * 9.81, 1e-12);
  // Turning x about +y lowers the bob: height −l sin q, so g₂ = ∂U/∂q = −m g l cos q.
  EXPECT_NEAR(g[1], -1.0 * 9.81 * 0.4, 1e-12);
  std::mt19937_64 rng(13);
  JointVector qdd, back;
  for (int k = 0; k < 50; ++k) {
    const JointVector qq = random_vector(rng, 2, 2.0), vv = random_vector(rng, 2, 2.0), tt = random_vector(rng, 2, 20.0);
    dyn.forward_dynamics(qq, vv, tt, qdd);
    dyn.inverse_dynamics(qq, vv, qdd, back);
    EXPECT_LT((back - tt).cwiseAbs().maxCoeff(), 1e-10);
  }
}

}  // namespace
}  // namespace motion::control
