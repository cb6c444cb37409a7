#include <gtest/gtest.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "chain_fixtures.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/crba.hpp"
#include "control/models/rnea.hpp"
#include "tools/bench/kdl_chain.hpp"

namespace motion::control {
namespace {

// KDL is the peer implementation: same model, 1,000 random states, both algorithms.
TEST(ChainVersusKdl, RneaAndMassMatrixAgreeOnTheSixAxisArm) {
  const ChainModel model = load_urdf(std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf");
  ASSERT_EQ(model.dof(), 6);
  ChainData data(model);
  const KDL::Chain chain = bench::to_kdl(model);
  ASSERT_EQ(chain.getNrOfJoints(), 6U);
  const Vec3& g = model.gravity();
  KDL::ChainIdSolver_RNE id(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::ChainDynParam dyn(chain, KDL::Vector(g.x(), g.y(), g.z()));

  std::mt19937_64 rng(2024);
  KDL::JntArray kq(6), kqd(6), kqdd(6), ktau(6);
  KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntSpaceInertiaMatrix km(6);
  JointVector tau;
  JointMatrix m;
  double worst_tau = 0.0, worst_m = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const JointVector q = test::random_vector(rng, 6, 3.2);
    const JointVector qd = test::random_vector(rng, 6, 3.0);
    const JointVector qdd = test::random_vector(rng, 6, 10.0);
    for (unsigned i = 0; i < 6; ++i) {
      kq(i) = q[i];
      kqd(i) = qd[i];
      kqdd(i) = qdd[i];
    }
    ASSERT_GE(id.CartToJnt(kq, kqd, kqdd, wrenches, ktau), 0);
    ASSERT_GE(dyn.JntToMass(kq, km), 0);
    rnea(model, data, q, qd, qdd, tau);
    crba(model, data, q, m);
    for (unsigned i = 0; i < 6; ++i) {
      worst_tau = std::max(worst_tau, std::abs(tau[i] - ktau(i)));
      for (unsigned j = 0; j < 6; ++j) worst_m = std::max(worst_m, std::abs(m(i, j) - km(i, j)));
    }
  }
  EXPECT_LT(worst_tau, 1e-9);
  EXPECT_LT(worst_m, 1e-9);
}

}  // namespace
}  // namespace motion::control
