// The regressor against the chain's own recursive Newton–Euler: Y(q, q̇, q̈)·π must be RNEA's
// torque plus the friction model's, for any chain, any parameters and any state.
#include <gtest/gtest.h>

#include <random>

#include "control/identification/chain_regressor.hpp"
#include "control/identification/physical_parameters.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/rnea.hpp"
#include "random_chain.hpp"

namespace motion::ident {
namespace {

JointTerms all_terms() {
  JointTerms t;
  t.stribeck = true;
  t.stribeck_velocity_rad_s = 0.3;
  t.smoothing_rad_s = 0.05;
  return t;
}

// τ of the chain as the plant sees it: RNEA (armature included) + friction + offset.
control::JointVector reference_torque(const control::ChainModel& model, const control::JointVector& q,
                                      const control::JointVector& qd, const control::JointVector& qdd,
                                      const control::JointVector& offset) {
  control::ChainData data(model);
  control::JointVector tau;
  control::rnea(model, data, q, qd, qdd, tau);
  for (Eigen::Index i = 0; i < model.dof(); ++i) tau[i] += model.spec(i).friction.torque(qd[i]) + offset[i];
  return tau;
}

TEST(ChainRegressor, ReproducesNewtonEulerForRandomChainsParametersAndStates) {
  std::mt19937_64 rng(20240611);
  const JointTerms terms = all_terms();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index n = 1 + trial % 7;
    const control::ChainModel model = test::random_chain(rng, n, terms);
    const ParameterLayout layout(n, terms);
    ChainRegressor regressor(model, layout);
    const control::JointVector offset = test::random_joint_vector(rng, n, 2.0);
    const Eigen::VectorXd pi = parameters_of(model, layout, &offset);
    Eigen::MatrixXd y(n, layout.size());
    for (int s = 0; s < 10; ++s) {
      const control::JointVector q = test::random_joint_vector(rng, n, 3.0);
      const control::JointVector qd = test::random_joint_vector(rng, n, 2.0);
      const control::JointVector qdd = test::random_joint_vector(rng, n, 5.0);
      regressor.compute(q, qd, qdd, y);
      const control::JointVector expected = reference_torque(model, q, qd, qdd, offset);
      const Eigen::VectorXd got = y * pi;
      for (Eigen::Index i = 0; i < n; ++i) {
        EXPECT_NEAR(got[i], expected[i], 1e-9 * (1.0 + std::abs(expected[i]))) << "trial " << trial << " joint " << i;
      }
    }
  }
}

TEST(ChainRegressor, ReproducesNewtonEulerOnTheUr5) {
  const control::ChainModel model = control::load_urdf(MOTION_ROBOTS_DIR "/ur5.urdf");
  const ParameterLayout layout(model.dof(), all_terms());
  ChainRegressor regressor(model, layout);
  std::mt19937_64 rng(7);
  const control::JointVector offset = control::JointVector::Zero(model.dof());
  const Eigen::VectorXd pi = parameters_of(model, layout, &offset);
  Eigen::MatrixXd y(model.dof(), layout.size());
  for (int s = 0; s < 50; ++s) {
    const control::JointVector q = test::random_joint_vector(rng, 6, 3.0);
    const control::JointVector qd = test::random_joint_vector(rng, 6, 2.0);
    const control::JointVector qdd = test::random_joint_vector(rng, 6, 5.0);
    regressor.compute(q, qd, qdd, y);
    const control::JointVector expected = reference_torque(model, q, qd, qdd, offset);
    EXPECT_LT((y * pi - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()));
  }
}

// The map back from π to a chain is the inverse of parameters_of for consistent links.
TEST(PhysicalParameters, ModelWithParametersOfGivesTheSameChainBack) {
  std::mt19937_64 rng(99);
  const JointTerms terms = all_terms();
  const control::ChainModel model = test::random_chain(rng, 5, terms);
  const ParameterLayout layout(5, terms);
  const Eigen::VectorXd pi = parameters_of(model, layout);
  const control::ChainModel back = model_with(model, layout, pi);
  EXPECT_LT((parameters_of(back, layout) - pi).cwiseAbs().maxCoeff(), 1e-12);
  for (Eigen::Index i = 0; i < 5; ++i) {
    EXPECT_NEAR(back.spec(i).link.mass_kg, model.spec(i).link.mass_kg, 1e-12);
    EXPECT_LT((back.spec(i).link.com_m - model.spec(i).link.com_m).norm(), 1e-12);
    EXPECT_LT((back.inertia_com(i) - model.inertia_com(i)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace motion::ident
