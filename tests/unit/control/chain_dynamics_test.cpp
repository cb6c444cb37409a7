#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "chain_fixtures.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/coriolis.hpp"
#include "control/models/crba.hpp"
#include "control/models/forward_dynamics.hpp"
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

TEST(ChainDynamics, RneaIsMassTimesAccelerationPlusCoriolisAndGravityOnRandomChains) {
  // RNEA and CRBA run in DH frames; C and g are computed in link and base frames by other code:
  // τ = M q̈ + C q̇ + g ties the two, on every joint count, prismatic joints and armature included.
  std::mt19937_64 rng(41);
  JointVector tau, bias, g;
  JointMatrix m, c;
  for (int n = 1; n <= kMaxJoints; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      const ChainModel model = test::random_chain(rng, n, true);
      ChainData data(model);
      const JointVector q = random_vector(rng, n, 3.2), qd = random_vector(rng, n, 3.0);
      const JointVector qdd = random_vector(rng, n, 10.0);
      rnea(model, data, q, qd, qdd, tau);
      crba(model, data, q, m);
      rnea(model, data, q, qd, JointVector::Zero(n), true, bias);
      coriolis_matrix(model, data, q, qd, c);
      gravity_torque(model, data, q, g);
      const double scale = std::max(1.0, tau.cwiseAbs().maxCoeff());
      EXPECT_LT((tau - (m * qdd + bias)).cwiseAbs().maxCoeff(), 1e-11 * scale) << "n = " << n;
      EXPECT_LT((tau - (m * qdd + c * qd + g)).cwiseAbs().maxCoeff(), 1e-10 * scale) << "n = " << n;
      EXPECT_LT((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-13 * std::max(1.0, m.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(ChainDynamics, ForwardDynamicsInvertsRneaOnRandomChains) {
  std::mt19937_64 rng(43);
  JointVector tau, qdd_back;
  for (int n = 1; n <= kMaxJoints; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      const ChainModel model = test::random_chain(rng, n, true);
      ChainData data(model);
      ForwardDynamics fd(model);
      const JointVector q = random_vector(rng, n, 3.2), qd = random_vector(rng, n, 3.0);
      const JointVector qdd = random_vector(rng, n, 10.0);
      rnea(model, data, q, qd, qdd, tau);
      fd.compute(model, data, q, qd, tau, qdd_back);
      ASSERT_EQ(qdd_back.size(), n);
      EXPECT_LT((qdd_back - qdd).cwiseAbs().maxCoeff(), 1e-7) << "n = " << n << ", trial " << trial;
    }
  }
}

TEST(SpatialAlgebra, Sym3TurnsAndShiftsAsTheMatrixFormulasDo) {
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 100; ++k) {
    Mat3 a;
    a << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
    const Mat3 i = a * a.transpose();
    const Sym3 s = Sym3::from(i);
    const double th = 3.0 * u(rng), al = 3.0 * u(rng);
    const Mat3 rz = Eigen::AngleAxisd(th, Vec3::UnitZ()).toRotationMatrix();
    const Mat3 rx = Eigen::AngleAxisd(al, Vec3::UnitX()).toRotationMatrix();
    EXPECT_LT((turned_about_z(s, std::cos(th), std::sin(th)).matrix() - rz * i * rz.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    const Sym3 tx = turned_about_x(s, std::cos(al), std::sin(al), std::cos(2.0 * al), std::sin(2.0 * al));
    EXPECT_LT((tx.matrix() - rx * i * rx.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    // A point body of mass m at c (about the old origin) moved to an origin from which the old lies at p.
    const double m = 1.0 + u(rng);
    const Vec3 c = vec(), p = vec();
    const Mat3 cx = skew(c), dx = skew(c + p);
    const Sym3 about_old = Sym3::from(i - m * cx * cx);
    const Mat3 shifted = shifted_inertia(about_old, m, v3(m * c), v3(p)).matrix();
    EXPECT_LT((shifted - (i - m * dx * dx)).cwiseAbs().maxCoeff(), 1e-13);
    // The acceleration tensor applies ω̇ × r + ω × (ω × r).
    const Vec3 w = vec(), wd = vec(), r = vec();
    const V3 got = acceleration_tensor(v3(w), v3(wd)) * v3(r);
    const Vec3 want = wd.cross(r) + w.cross(w.cross(r));
    EXPECT_LT((Vec3(got.x, got.y, got.z) - want).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(DhFrames, ComposeToTheLinkFramesOfForwardKinematics) {
  // Base frame · Π (origin, Rx(α) Rz(θ)) · (frame i' in link i)⁻¹ is link i's frame at every q.
  std::mt19937_64 rng(47);
  for (int n = 1; n <= kMaxJoints; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      const ChainModel model = test::random_chain(rng, n);
      const DhChain& dh = model.dh();
      ChainData data(model);
      const JointVector q = random_vector(rng, n, 3.2);
      forward_kinematics(model, q, data);
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.linear() = dh.base_rotation;
      t.translation() = dh.base_origin_m;
      for (int i = 0; i < n; ++i) {
        const DhJoint& j = dh.joint[i];
        Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
        const double theta = j.revolute ? j.theta0_rad + q[i] : j.theta0_rad;
        const Mat3 rx = Eigen::AngleAxisd(std::atan2(j.sin_alpha, j.cos_alpha), Vec3::UnitX()).toRotationMatrix();
        x.linear() = rx * Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
        x.translation() = j.revolute ? j.origin_m : Vec3(j.origin_m + q[i] * j.slide_axis);
        t = t * x;
        Eigen::Isometry3d primed = Eigen::Isometry3d::Identity();
        primed.linear() = dh.frame_rotation[i];
        primed.translation() = dh.frame_origin_m[i];
        const Eigen::Isometry3d link = t * primed.inverse();
        EXPECT_LT((link.linear() - data.world_r[i]).cwiseAbs().maxCoeff(), 1e-12) << "n = " << n;
        EXPECT_LT((link.translation() - data.world_p[i]).cwiseAbs().maxCoeff(), 1e-12) << "n = " << n;
      }
    }
  }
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
