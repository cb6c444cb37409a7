// Physical consistency: the pseudo-inertia test against the triangle inequality, and the
// consistent fit, which must leave a consistent set where it is and must always return one.
#include <gtest/gtest.h>

#include <random>

#include "control/identification/consistent_fit.hpp"
#include "control/identification/physical_consistency.hpp"
#include "control/identification/physical_parameters.hpp"
#include "control/io/urdf_loader.hpp"
#include "random_chain.hpp"

namespace motion::ident {
namespace {

TEST(PhysicalConsistency, PseudoInertiaIsPositiveExactlyWhenTheTriangleInequalityHolds) {
  std::mt19937_64 rng(4);
  const ParameterLayout layout(1, JointTerms{});
  // One link at its centre of mass (no first moment), its inertia set below.
  Eigen::VectorXd pi = parameters_of(test::random_chain(rng, 1, JointTerms{}), layout);
  for (Inertial p : {Inertial::kMx, Inertial::kMy, Inertial::kMz, Inertial::kIxy, Inertial::kIxz, Inertial::kIyz}) {
    pi[layout.inertial(0, p)] = 0.0;
  }
  pi[layout.inertial(0, Inertial::kMass)] = 2.0;
  // Principal moments about the centre of mass (here the origin): 1, 1, 1.9 < 2 is realisable,
  // 1, 1, 2.1 > 1 + 1 is not (no mass distribution has it).
  for (double izz : {1.9, 2.1}) {
    pi[layout.inertial(0, Inertial::kIxx)] = 1.0;
    pi[layout.inertial(0, Inertial::kIyy)] = 1.0;
    pi[layout.inertial(0, Inertial::kIzz)] = izz;
    EXPECT_EQ(physically_consistent(layout, pi), izz < 2.0) << izz;
  }
  pi[layout.inertial(0, Inertial::kIzz)] = 1.5;
  pi[layout.inertial(0, Inertial::kMass)] = -1.0;
  EXPECT_FALSE(physically_consistent(layout, pi));
}

TEST(PhysicalConsistency, PseudoInertiaAndParametersAreInverseMaps) {
  std::mt19937_64 rng(5);
  const control::ChainModel model = test::random_chain(rng, 3, JointTerms{});
  const ParameterLayout layout(3, JointTerms{});
  const Eigen::VectorXd pi = parameters_of(model, layout);
  EXPECT_TRUE(physically_consistent(layout, pi));
  for (Eigen::Index i = 0; i < 3; ++i) {
    EXPECT_LT((link_parameters(pseudo_inertia(pi, i)) - pi.segment<kInertialPerLink>(i * kInertialPerLink)).norm(), 1e-12);
  }
}

struct Ur5Fixture {
  control::ChainModel model = control::load_urdf(MOTION_ROBOTS_DIR "/ur5.urdf");
  ParameterLayout layout{model.dof(), JointTerms{}};
  ChainRegressor regressor{model, layout};
  BaseParameters base = find_base_parameters(regressor);
};

TEST(ConsistentFit, LeavesAConsistentSetUnchanged) {
  Ur5Fixture f;
  control::JointVector offset = control::JointVector::Constant(6, 0.3);
  Eigen::VectorXd pi = parameters_of(f.model, f.layout, &offset);
  for (Eigen::Index j = 0; j < 6; ++j) {
    pi[f.layout.term(j, JointTerm::kCoulomb)] = 1.0 + 0.1 * static_cast<double>(j);
    pi[f.layout.term(j, JointTerm::kViscous)] = 0.5;
    pi[f.layout.term(j, JointTerm::kArmature)] = 0.01;
  }
  ASSERT_TRUE(physically_consistent(f.layout, pi));
  const Eigen::VectorXd b = f.base.from_full(pi);
  const Eigen::MatrixXd information = Eigen::MatrixXd::Identity(f.base.size(), f.base.size()) * 1e6;
  const ConsistentParameters out = consistent_parameters(f.layout, f.base, b, information, pi);
  EXPECT_LT((out.pi - pi).cwiseAbs().maxCoeff(), 1e-9 * pi.cwiseAbs().maxCoeff());
  EXPECT_LT(out.mahalanobis, 1e-6);
}

// The truth is consistent, so the constrained minimum is within the prior's tiny pull of the
// estimate: the fit must reach it from the nominal model however far that is.
TEST(ConsistentFit, ReachesConsistentBaseParametersFromAnotherPrior) {
  Ur5Fixture f;
  std::mt19937_64 rng(8);
  // The truth: heavier links with moved centres of mass, friction on every joint.
  std::vector<control::ChainJointSpec> specs;
  for (Eigen::Index i = 0; i < 6; ++i) {
    control::ChainJointSpec s = f.model.spec(i);
    s.link.mass_kg *= 1.4;
    s.link.com_m += 0.02 * test::random_joint_vector(rng, 3, 1.0).head<3>();
    s.link.inertia_kgm2 = s.link.inertia_kgm2 * 1.3 + test::random_inertia(rng, 1e-3);
    s.friction.coulomb_nm = 2.0;
    s.friction.static_nm = 2.0;
    s.friction.viscous_nm_s = 0.8;
    specs.push_back(s);
  }
  const control::ChainModel truth("truth", specs, f.model.gravity());
  const Eigen::VectorXd pi_true = parameters_of(truth, f.layout);
  const Eigen::VectorXd b = f.base.from_full(pi_true);
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(f.base.size(), f.base.size());
  for (Eigen::Index k = 0; k < f.base.size(); ++k) information(k, k) = 1.0 / std::pow(1e-4 * (1.0 + std::abs(b[k])), 2);
  const Eigen::VectorXd prior = parameters_of(f.model, f.layout);
  const ConsistentParameters out = consistent_parameters(f.layout, f.base, b, information, prior);
  EXPECT_TRUE(physically_consistent(f.layout, out.pi));
  EXPECT_LT(out.mahalanobis, 1e-2) << "within a hundredth of a standard deviation of every base parameter";
  for (Eigen::Index k = 0; k < f.base.size(); ++k) {
    EXPECT_NEAR(out.base[k], b[k], 1e-5 * (1.0 + std::abs(b[k]))) << f.base.name(f.layout, k);
  }
}

// Data that no consistent link explains (a negative mass combination) still give a consistent
// set, the nearest one in the estimate's metric.
TEST(ConsistentFit, AlwaysReturnsAConsistentSet) {
  Ur5Fixture f;
  const Eigen::VectorXd prior = parameters_of(f.model, f.layout);
  Eigen::VectorXd b = f.base.from_full(prior);
  std::mt19937_64 rng(9);
  for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = -std::abs(b[k]) - 0.5 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  const ConsistentParameters out =
      consistent_parameters(f.layout, f.base, b, Eigen::MatrixXd::Identity(b.size(), b.size()), prior);
  EXPECT_TRUE(physically_consistent(f.layout, out.pi));
  EXPECT_GT(out.mahalanobis, 0.1);
}

}  // namespace
}  // namespace motion::ident
