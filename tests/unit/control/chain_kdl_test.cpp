#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "chain_fixtures.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/crba.hpp"
#include "control/models/forward_dynamics.hpp"
#include "control/models/kinematics.hpp"
#include "control/models/rnea.hpp"
#include "tools/bench/kdl_chain.hpp"

namespace motion::control {
namespace {

const std::string kUr5 = std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf";

KDL::JntArray to_kdl(const JointVector& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a(static_cast<unsigned>(i)) = v[i];
  return a;
}

/// Largest differences between ours and KDL's RNEA, mass matrix and forward dynamics over
/// `states` random states, and the scale of the values compared.
struct Worst {
  double tau = 0.0, mass = 0.0, qdd = 0.0, scale = 0.0;
};

Worst compare_with_kdl(const ChainModel& model, const KDL::Chain& chain, std::mt19937_64& rng, int states) {
  const auto n = static_cast<unsigned>(model.dof());
  ChainData data(model);
  ForwardDynamics fd(model);
  const Vec3& g = model.gravity();
  const KDL::Vector gravity(g.x(), g.y(), g.z());
  KDL::ChainIdSolver_RNE id(chain, gravity);
  KDL::ChainDynParam dyn(chain, gravity);
  KDL::ChainFdSolver_RNE kfd(chain, gravity);
  const KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray ktau(n), kqdd(n);
  KDL::JntSpaceInertiaMatrix km(n);
  JointVector tau, qdd_out;
  JointMatrix m;
  Worst w;
  for (int k = 0; k < states; ++k) {
    const JointVector q = test::random_vector(rng, model.dof(), 3.2);
    const JointVector qd = test::random_vector(rng, model.dof(), 3.0);
    const JointVector qdd = test::random_vector(rng, model.dof(), 10.0);
    const KDL::JntArray kq = to_kdl(q), kqd = to_kdl(qd), kqdd_in = to_kdl(qdd);
    EXPECT_GE(id.CartToJnt(kq, kqd, kqdd_in, wrenches, ktau), 0);
    EXPECT_GE(dyn.JntToMass(kq, km), 0);
    EXPECT_GE(kfd.CartToJnt(kq, kqd, kqdd_in, wrenches, kqdd), 0);  // kqdd_in is a torque here
    rnea(model, data, q, qd, qdd, tau);
    crba(model, data, q, m);
    fd.compute(model, data, q, qd, qdd, qdd_out);
    for (unsigned i = 0; i < n; ++i) {
      w.tau = std::max(w.tau, std::abs(tau[i] - ktau(i)));
      w.qdd = std::max(w.qdd, std::abs(qdd_out[i] - kqdd(i)));
      w.scale = std::max(w.scale, std::abs(tau[i]));
      for (unsigned j = 0; j < n; ++j) w.mass = std::max(w.mass, std::abs(m(i, j) - km(i, j)));
    }
  }
  return w;
}

/// The chain the benchmarks compare with: root to the last movable joint's link.
KDL::Chain ur5_kdl_chain(const ChainModel& model) {
  return bench::kdl_chain_from_urdf(kUr5, model.spec(model.dof() - 1).link_name);
}

TEST(KdlChainFromUrdf, HasOneSegmentPerJointAtItsOriginLikeKdlParser) {
  const ChainModel model = load_urdf(kUr5);
  // The URDF has six movable joints and one fixed flange: the tree has a segment for each of
  // the seven joints (and the root's), the chain to the last moving link one per movable joint.
  const KDL::Tree tree = bench::kdl_tree_from_urdf(kUr5);
  EXPECT_EQ(tree.getNrOfSegments(), 7U);
  EXPECT_EQ(tree.getNrOfJoints(), 6U);
  const KDL::Chain chain = ur5_kdl_chain(model);
  ASSERT_EQ(chain.getNrOfJoints(), 6U);
  ASSERT_EQ(chain.getNrOfSegments(), 6U);
  EXPECT_EQ(bench::to_kdl(model).getNrOfSegments(), 6U);
  for (unsigned i = 0; i < 6; ++i) {
    EXPECT_NE(chain.getSegment(i).getJoint().getType(), KDL::Joint::Fixed);
    EXPECT_EQ(chain.getSegment(i).getName(), model.spec(i).link_name);
    EXPECT_EQ(chain.getSegment(i).getJoint().getName(), model.spec(i).name);
  }
  EXPECT_THROW(bench::kdl_chain_from_urdf(kUr5, "no_such_link"), std::runtime_error);
  // Each segment's tip, at every q, is our link frame.
  ChainData data(model);
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937_64 rng(31);
  for (int k = 0; k < 100; ++k) {
    const JointVector q = test::random_vector(rng, 6, 3.2);
    forward_kinematics(model, q, data);
    for (int i = 0; i < 6; ++i) {
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(to_kdl(q), f, i + 1), 0);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(f.p(r), data.world_p[i][r], 1e-12);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.M(r, c), data.world_r[i](r, c), 1e-12);
      }
    }
  }
}

TEST(ChainVersusKdl, RneaMassMatrixAndForwardDynamicsAgreeOnTheSixAxisArm) {
  const ChainModel model = load_urdf(kUr5);
  std::mt19937_64 rng(2024);
  const Worst w = compare_with_kdl(model, ur5_kdl_chain(model), rng, 1000);
  EXPECT_LT(w.tau, 1e-9);
  EXPECT_LT(w.mass, 1e-9);
  EXPECT_LT(w.qdd, 1e-7);
  EXPECT_GT(w.scale, 1.0);  // the states load the arm: the comparison is not of zeros
}

TEST(ChainVersusKdl, TheMasslessFlangeSegmentChangesNothing) {
  // To tool0 the chain gains kdl_parser's fixed segment for the flange joint; it carries no
  // mass, so KDL's torques and mass matrix are those of the six-segment chain.
  const ChainModel model = load_urdf(kUr5);
  const KDL::Chain to_flange = bench::kdl_chain_from_urdf(kUr5, "tool0");
  ASSERT_EQ(to_flange.getNrOfSegments(), 7U);
  ASSERT_EQ(to_flange.getNrOfJoints(), 6U);
  EXPECT_EQ(to_flange.getSegment(6).getJoint().getType(), KDL::Joint::Fixed);
  std::mt19937_64 rng(2025);
  const Worst w = compare_with_kdl(model, to_flange, rng, 100);
  EXPECT_LT(w.tau, 1e-9);
  EXPECT_LT(w.mass, 1e-9);
}

TEST(ChainVersusKdl, AgreeOnRandomChainsOfEveryLength) {
  // Every joint count takes its own fixed-size path; the random geometry covers general,
  // parallel, intersecting and collinear axes, prismatic joints and off-axis joint directions.
  std::mt19937_64 rng(77);
  for (int n = 1; n <= kMaxJoints; ++n) {
    for (int trial = 0; trial < 12; ++trial) {
      const ChainModel model = test::random_chain(rng, n);
      const KDL::Chain chain = bench::to_kdl(model);
      ASSERT_EQ(chain.getNrOfSegments(), static_cast<unsigned>(n));
      const Worst w = compare_with_kdl(model, chain, rng, 20);
      const double tol = 1e-10 * std::max(1.0, w.scale);
      EXPECT_LT(w.tau, tol) << "n = " << n << ", trial " << trial;
      EXPECT_LT(w.mass, 1e-10) << "n = " << n << ", trial " << trial;
      EXPECT_LT(w.qdd, 1e-6 * std::max(1.0, w.scale)) << "n = " << n << ", trial " << trial;
    }
  }
}

}  // namespace
}  // namespace motion::control
