// The excitation runs' gain rule: the law model's inertia against the lightest arm's, the delay
// rule and the step error, against closed forms on chains whose mass matrix is known.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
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

TEST(TrackingGains, AModelAgainstItselfHasTheRatioOne) {
  const control::ChainModel two = vertical_chain({0.3, 0.1});
  EXPECT_NEAR(inertia_ratio_bound(two, two, still(2), control::JointVector::Zero(2)), 1.0, 1e-12);
}

TEST(TrackingGains, OneJointsRatioIsItsInertiaRatio) {
  EXPECT_NEAR(inertia_ratio_bound(vertical_chain({0.5}), vertical_chain({0.2}), still(1), control::JointVector::Zero(1)), 0.5 / 0.2,
              1e-12);
}

TEST(TrackingGains, CoupledJointsRatioIsTheLargerRootOfTheGeneralisedProblem) {
  // M = [[a + b, b], [b, b]] on the vertical chain; the law's model has a' and b'. The largest
  // λ of M̂ v = λ M v is the larger root of det(M̂ − λ M) = 0, a quadratic.
  const double a = 0.3, b = 0.1, ah = 0.35, bh = 0.25;
  const double det_m = (a + b) * b - b * b;
  const double det_h = (ah + bh) * bh - bh * bh;
  // det(M̂ − λM) = det(M) λ² − (m̂11 m22 + m̂22 m11 − 2 m̂12 m12) λ + det(M̂).
  const double p = ((ah + bh) * b + bh * (a + b) - 2.0 * bh * b) / det_m, q = det_h / det_m;
  const double largest = 0.5 * (p + std::sqrt(p * p - 4.0 * q));
  const double s = inertia_ratio_bound(vertical_chain({ah, bh}), vertical_chain({a, b}), still(2), control::JointVector::Zero(2));
  EXPECT_NEAR(s, largest, 1e-9 * largest);
  EXPECT_GT(s, bh / b - 1e-12) << "at least the ratio along the lighter joint's own direction";
  // And the delay rule gives back its phase: 3 ωn s τ = φ.
  const double wn = delay_limited_natural_frequency(s, 2e-3, 0.3);
  EXPECT_NEAR(3.0 * wn * s * 2e-3, 0.3, 1e-12);
}

TEST(TrackingGains, TheLightestPayloadIsTheLeastMassAndMustNotExceedTheBound) {
  PayloadBound p;
  p.mass_kg = 2.0;
  p.min_mass_kg = 0.5;
  EXPECT_EQ(lightest(p).mass_kg, 0.5);
  EXPECT_EQ(lightest(p).radius_m, p.radius_m);
  p.min_mass_kg = 3.0;
  EXPECT_THROW(lightest(p), std::invalid_argument);
}

TEST(TrackingGains, TheStepErrorPeakIsTheTriplePolesImpulseResponsePeak) {
  // e(t) = (d/J) t² e^{−ωn t} / 2 peaks at t = 2/ωn.
  const double d = 3.0, j = 0.4, wn = 12.0, t = 2.0 / wn;
  EXPECT_NEAR(step_error_peak_rad(d, j, wn), d / j * t * t * std::exp(-wn * t) / 2.0, 1e-15);
}

}  // namespace
}  // namespace motion::ident_tool
