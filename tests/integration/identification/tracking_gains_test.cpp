// The excitation runs' gain rule: the triple pole, and the coupled derivative mode the per-joint
// rule does not see, against closed forms on chains whose mass matrix is known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/models/chain_model.hpp"
#include "tools/motion-ident/tracking_gains.hpp"

namespace motion::ident_tool {
namespace {

// Joints about z, each link's centre of mass on its joint's axis, so with
// every joint on the same vertical line M is constant: M_ij = Σ_{k ≥ max(i,j)} Izz_k.
control::ChainModel vertical_chain(const std::vector<double>& izz) {
  std::vector<control::ChainJointSpec> specs;
  for (std::size_t i = 0; i < izz.size(); ++i) {
    control::ChainJointSpec s;
    s.name = "j" + std::to_string(i);
    s.link_name = "l" + std::to_string(i);
    s.origin_xyz_m = control::Vec3(0.0, 0.0, 0.1);
    s.link.mass_kg = 1.0;
    s.link.inertia_kgm2 = control::Vec3(izz[i], izz[i], izz[i]).asDiagonal();
    specs.push_back(s);
  }
  return control::ChainModel("vertical", specs, control::Vec3(0.0, 0.0, -9.81));
}

ident::FourierExcitation still(Eigen::Index n) {
  ident::FourierExcitation e;
  e.a = Eigen::MatrixXd::Zero(n, 1);
  e.b = Eigen::MatrixXd::Zero(n, 1);
  e.offset_rad = control::JointVector::Zero(n);
  return e;
}

TEST(TrackingGains, TheTriplePoleIsThePolynomialsOnlyRoot) {
  control::JointVector j(2);
  j << 0.4, 2.5;
  const double wn = 30.0;
  const auto g = triple_pole_gains(j, wn);
  for (Eigen::Index i = 0; i < 2; ++i) {
    const auto& k = g[static_cast<std::size_t>(i)];
    // J s³ + Kd s² + Kp s + Ki = J (s + ωn)³: its value and first two derivatives vanish at −ωn.
    const double s = -wn, jj = j[i];
    EXPECT_NEAR(jj * s * s * s + k.kd * s * s + k.kp * s + k.ki, 0.0, 1e-9 * k.ki);
    EXPECT_NEAR(3 * jj * s * s + 2 * k.kd * s + k.kp, 0.0, 1e-9 * k.kp);
    EXPECT_NEAR(6 * jj * s + 2 * k.kd, 0.0, 1e-9 * k.kd);
  }
}

TEST(TrackingGains, OneJointsDerivativeModeIsItsInertiaRatio) {
  const control::ChainModel one = vertical_chain({0.2});
  control::JointVector j(1);
  j << 0.5;
  EXPECT_NEAR(derivative_speed_ratio(one, still(1), control::JointVector::Zero(1), j), 0.5 / 0.2, 1e-12);
}

TEST(TrackingGains, CoupledJointsRunFasterThanTheirDiagonalsSay) {
  // M = [[a + b, b], [b, b]]: the per-joint rule sizes each joint on its diagonal, J = diag(M);
  // the largest λ of diag(M) v = λ M v is the larger root of det(D − λ M) = 0, a quadratic.
  const double a = 0.3, b = 0.1;
  const control::ChainModel two = vertical_chain({a, b});
  control::JointVector j(2);
  j << a + b, b;
  const double det_m = (a + b) * b - b * b;
  // det(D − λM) = det(M) λ² − (d1 m22 + d2 m11) λ + d1 d2, with d = diag(M).
  const double p = (j[0] * b + j[1] * (a + b)) / det_m, q = j[0] * j[1] / det_m;
  const double largest = 0.5 * (p + std::sqrt(p * p - 4.0 * q));
  const double s = derivative_speed_ratio(two, still(2), control::JointVector::Zero(2), j);
  EXPECT_NEAR(s, largest, 1e-9 * largest);
  EXPECT_GT(s, 1.0) << "coupling makes a mode faster than either joint alone";
  // And the delay rule gives back its phase: 3 ωn s τ = φ.
  const double wn = delay_limited_natural_frequency(s, 2e-3, 0.3);
  EXPECT_NEAR(3.0 * wn * s * 2e-3, 0.3, 1e-12);
}

}  // namespace
}  // namespace motion::ident_tool
