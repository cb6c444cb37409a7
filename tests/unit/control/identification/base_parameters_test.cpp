// Base parameters: Y_b K = Y for states never seen by the decomposition, and least squares on
// noise-free synthetic torques returns exactly K π of the chain that made them.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/QR>

#include "control/identification/base_parameters.hpp"
#include "control/identification/physical_parameters.hpp"
#include "control/io/urdf_loader.hpp"
#include "random_chain.hpp"

namespace motion::ident {
namespace {

Eigen::MatrixXd stacked(ChainRegressor& regressor, std::mt19937_64& rng, int samples) {
  const Eigen::Index n = regressor.dof();
  Eigen::MatrixXd y(samples * n, regressor.parameters());
  for (int s = 0; s < samples; ++s) {
    regressor.compute(test::random_joint_vector(rng, n, 3.0), test::random_joint_vector(rng, n, 2.0),
                      test::random_joint_vector(rng, n, 5.0), y.middleRows(s * n, n));
  }
  return y;
}

TEST(BaseParameters, TheBaseColumnsSpanTheFullRegressorOnNewStates) {
  std::mt19937_64 rng(3);
  for (Eigen::Index n : {1, 2, 4, 6}) {
    const control::ChainModel model = test::random_chain(rng, n, JointTerms{});
    const ParameterLayout layout(n, JointTerms{});
    ChainRegressor regressor(model, layout);
    const BaseParameters base = find_base_parameters(regressor);
    const Eigen::MatrixXd y = stacked(regressor, rng, 50);
    // Y π = Y_b K π for every π: Y = Y_b K.
    EXPECT_LT((base.select(y) * base.map() - y).cwiseAbs().maxCoeff(), 1e-8 * y.cwiseAbs().maxCoeff()) << n << " joints";
    EXPECT_LT(base.size(), layout.size());
  }
}

TEST(BaseParameters, AreRecoveredExactlyFromNoiseFreeSyntheticData) {
  const control::ChainModel model = control::load_urdf(MOTION_ROBOTS_DIR "/ur5.urdf");
  JointTerms terms;
  const ParameterLayout layout(model.dof(), terms);
  ChainRegressor regressor(model, layout);
  const BaseParameters base = find_base_parameters(regressor, BaseParameterOptions{.seed = 11});
  std::mt19937_64 rng(12);
  // A truth that differs from the file: heavier links, friction, offsets.
  control::JointVector offset = test::random_joint_vector(rng, 6, 1.0);
  Eigen::VectorXd truth = parameters_of(model, layout, &offset);
  for (Eigen::Index k = 0; k < truth.size(); ++k) truth[k] *= 1.0 + 0.3 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  const Eigen::MatrixXd y = stacked(regressor, rng, 300);
  const Eigen::VectorXd tau = y * truth;
  const Eigen::VectorXd estimate = base.select(y).colPivHouseholderQr().solve(tau);
  const Eigen::VectorXd expected = base.from_full(truth);
  for (Eigen::Index k = 0; k < base.size(); ++k) {
    EXPECT_NEAR(estimate[k], expected[k], 1e-9 * (1.0 + std::abs(expected[k]))) << base.name(layout, k);
  }
}

// A planar two-link arm about parallel z axes: the closed-form regrouping is known. The first
// link's inertia about its axis and the second's mass collapse into Izz1 + a² m2 (a the
// length of link 1), its first moment along the arm absorbs the second link's mass.
TEST(BaseParameters, PlanarTwoLinkRegroupingMatchesTheClosedForm) {
  const double a = 0.7;
  std::vector<control::ChainJointSpec> joints(2);
  for (int i = 0; i < 2; ++i) {
    joints[static_cast<std::size_t>(i)].name = "j" + std::to_string(i + 1);
    joints[static_cast<std::size_t>(i)].link_name = "l" + std::to_string(i + 1);
    joints[static_cast<std::size_t>(i)].link.mass_kg = 1.0;
    joints[static_cast<std::size_t>(i)].link.inertia_kgm2 = control::Mat3::Identity() * 0.1;
  }
  joints[1].origin_xyz_m = control::Vec3(a, 0.0, 0.0);
  // Gravity in the plane of motion.
  const control::ChainModel model("planar", joints, control::Vec3(0.0, -9.81, 0.0));
  JointTerms terms;
  terms.coulomb = terms.viscous = terms.offset = terms.armature = false;
  const ParameterLayout layout(2, terms);
  ChainRegressor regressor(model, layout);
  const BaseParameters base = find_base_parameters(regressor);
  // Six combinations: Izz1 + a² m2, mx1 + a m2, my1, Izz2, mx2, my2 (the masses never act alone).
  EXPECT_EQ(base.size(), 6);
  const Eigen::MatrixXd k = base.map();
  // Whatever the pivoting chose, K must map (m2 = 1, everything else 0) to a² on the Izz1
  // combination and a on the mx1 combination: check through the torques it predicts.
  const Eigen::VectorXd m2 = k.col(layout.inertial(1, Inertial::kMass));
  const Eigen::VectorXd equivalent =
      a * a * k.col(layout.inertial(0, Inertial::kIzz)) + a * k.col(layout.inertial(0, Inertial::kMx));
  EXPECT_LT((m2 - equivalent).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NE(base.regrouping(layout).find("not identifiable:"), std::string::npos);
}

}  // namespace
}  // namespace motion::ident
