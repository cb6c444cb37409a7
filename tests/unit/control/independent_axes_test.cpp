// Independent axes against a second implementation: each axis as a one-joint chain (RNEA,
// CRBA) with its inertia about the joint axis, and the power balance dE/dt = q̇ᵀτ.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "control/io/yaml_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/independent_axes.hpp"
#include "tests/unit/control/chain_fixtures.hpp"

namespace motion::control {
namespace {

ChainDynamics one_joint(double izz) {
  const std::string yaml = "name: axis\ngravity: [0, 0, -9.81]\njoints:\n  - name: j\n    type: revolute\n"
                           "    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n    axis: [0, 0, 1]\n    link:\n"
                           "      name: l\n      mass: 2.0\n      com: [0, 0, 0.1]\n"
                           "      inertia: {ixx: 0.5, iyy: 0.5, izz: " + std::to_string(izz) + ", ixy: 0, ixz: 0, iyz: 0}\n";
  return ChainDynamics(load_chain_yaml_string(yaml, "one_joint"));
}

TEST(IndependentAxes, EachAxisIsTheOneJointChainOfItsInertia) {
  const std::vector<double> j = {0.01, 0.25, 3.0};
  IndependentAxes model(j);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = test::random_vector(rng, 3, 3.0), qd = test::random_vector(rng, 3, 5.0);
    const JointVector qdd = test::random_vector(rng, 3, 50.0);
    JointMatrix m, c;
    JointVector g, tau;
    model.mass_matrix(q, m);
    model.coriolis_matrix(q, qd, c);
    model.gravity(q, g);
    model.inverse_dynamics(q, qd, qdd, tau);
    for (Eigen::Index i = 0; i < 3; ++i) {
      ChainDynamics chain = one_joint(j[static_cast<std::size_t>(i)]);
      JointVector qi(1), qdi(1), qddi(1), taui(1), gi(1);
      JointMatrix mi;
      qi << q[i];
      qdi << qd[i];
      qddi << qdd[i];
      chain.mass_matrix(qi, mi);
      chain.inverse_dynamics(qi, qdi, qddi, taui);
      chain.gravity(qi, gi);
      EXPECT_NEAR(m(i, i), mi(0, 0), 1e-12);
      EXPECT_NEAR(tau[i], taui[0], 1e-9);
      EXPECT_NEAR(g[i], gi[0], 1e-12);
      for (Eigen::Index k = 0; k < 3; ++k) {
        if (k != i) {
          EXPECT_EQ(m(i, k), 0.0) << "axes do not act on each other";
        }
        EXPECT_EQ(c(i, k), 0.0);
      }
    }
    // Power balance: d/dt ½ q̇ᵀMq̇ = q̇ᵀ M q̈ = q̇ᵀ τ, checked by a central difference.
    const double h = 1e-6;
    const double e1 = model.energy(q, qd + h * qdd), e0 = model.energy(q, qd - h * qdd);
    EXPECT_NEAR((e1 - e0) / (2.0 * h), qd.dot(tau), 1e-5 * (1.0 + std::abs(qd.dot(tau))));
  }
}

TEST(IndependentAxes, RefusesWhatIsNotAnInertia) {
  EXPECT_THROW(IndependentAxes(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(IndependentAxes(std::vector<double>{0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(IndependentAxes(std::vector<double>{0.1, -1.0}), std::invalid_argument);
  EXPECT_THROW(IndependentAxes(std::vector<double>(static_cast<std::size_t>(kMaxJoints) + 1, 1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace motion::control
