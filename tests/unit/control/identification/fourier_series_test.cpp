// The cycle's Fourier series (control::FourierSeries) against the design's (ident::FourierExcitation),
// and the limit check: closed-form peaks, and no instant above a limit the check passed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "control/identification/fourier_excitation.hpp"
#include "control/trajectory/fourier_series.hpp"

namespace motion::ident {
namespace {

FourierExcitation random_excitation(std::mt19937_64& rng, Eigen::Index n, int harmonics) {
  std::normal_distribution<double> g(0.0, 1.0);
  FourierExcitation e;
  e.period_s = 1.0 + std::abs(g(rng));
  e.a = Eigen::MatrixXd(n, harmonics);
  e.b = Eigen::MatrixXd(n, harmonics);
  for (Eigen::Index k = 0; k < e.a.size(); ++k) {
    e.a(k) = g(rng);
    e.b(k) = g(rng);
  }
  e.offset_rad = control::JointVector::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) e.offset_rad[j] = g(rng);
  e.make_rest_at_start();
  return e;
}

TEST(FourierSeries, SamplesWhatTheDesignSamples) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const FourierExcitation e = random_excitation(rng, 1 + trial % 6, 2 + trial % 8);
    const control::FourierSeries s = e.series();
    ASSERT_TRUE(s.valid());
    EXPECT_TRUE(s.at_rest_at_start());
    control::JointVector q, qd, qdd;
    control::JointReference r;
    for (int k = 0; k < 50; ++k) {
      const double t = 3.7 * e.period_s * k / 50;
      e.sample(t, q, qd, qdd);
      s.sample(t, r);
      EXPECT_LT((r.position - q).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((r.velocity - qd).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((r.acceleration - qdd).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(FourierSeries, DerivativesAreThoseOfThePosition) {
  std::mt19937_64 rng(11);
  const control::FourierSeries s = random_excitation(rng, 3, 5).series();
  control::JointReference lo, mid, hi;
  const double h = 1e-5;
  for (int k = 0; k < 20; ++k) {
    const double t = s.period_s * k / 20;
    s.sample(t - h, lo);
    s.sample(t, mid);
    s.sample(t + h, hi);
    EXPECT_LT(((hi.position - lo.position) / (2 * h) - mid.velocity).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT(((hi.velocity - lo.velocity) / (2 * h) - mid.acceleration).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(FourierSeries, TooManyHarmonicsForTheCycleAreRefused) {
  std::mt19937_64 rng(3);
  EXPECT_THROW(random_excitation(rng, 2, control::kMaxHarmonics + 1).series(), std::invalid_argument);
}

/// q̇ = cos ωt − cos 2ωt: at rest at 0 (q̈(0) = 0 too), its peak |q̇| is 2, at t = T/2.
control::FourierSeries two_harmonics() {
  control::FourierSeries s;
  s.period_s = 2.0;
  s.dof = 1;
  s.harmonics = 2;
  s.a[0][0] = 1.0;
  s.a[0][1] = -1.0;
  return s;
}

control::JointLimits limits(double v, double a, Eigen::Index n = 1) {
  control::JointLimits l;
  l.velocity = control::JointVector::Constant(n, v);
  l.acceleration = control::JointVector::Constant(n, a);
  l.jerk = control::JointVector::Constant(n, 1e9);
  return l;
}

TEST(FourierSeries, CheckFindsTheClosedFormVelocityPeak) {
  const control::FourierSeries s = two_harmonics();
  ASSERT_TRUE(s.at_rest_at_start());
  const control::JointVector lo = control::JointVector::Constant(1, -10.0), hi = -lo;
  int joint = -1;
  EXPECT_EQ(control::check_series(s, lo, hi, limits(2.01, 100.0), 4096, joint), control::SeriesCheck::kOk);
  EXPECT_EQ(joint, -1);
  EXPECT_EQ(control::check_series(s, lo, hi, limits(1.99, 100.0), 4096, joint), control::SeriesCheck::kVelocity);
  EXPECT_EQ(joint, 0);
  // |q̈| = ω |2 sin 2ωt − sin ωt| ≤ 3ω; a limit below its sampled peak fails, one at 3ω passes.
  const double w = std::numbers::pi;
  EXPECT_EQ(control::check_series(s, lo, hi, limits(2.01, 3.0 * w), 4096, joint), control::SeriesCheck::kOk);
  EXPECT_EQ(control::check_series(s, lo, hi, limits(2.01, 2.0 * w), 4096, joint), control::SeriesCheck::kAcceleration);
  control::FourierSeries moving = s;
  moving.a[0][1] = -0.5;
  EXPECT_EQ(control::check_series(moving, lo, hi, limits(10.0, 100.0), 4096, joint), control::SeriesCheck::kInvalid);
}

TEST(FourierSeries, NoInstantExceedsALimitTheCheckPassed) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const control::FourierSeries s = random_excitation(rng, 2, 5).series();
    // Limits just above the coarse check's own answer: the check must pass only if every
    // instant (here 10⁵ of a period) stays within them.
    control::JointVector lo = control::JointVector::Constant(2, -1e9), hi = -lo;
    control::JointReference r;
    double v_peak = 0.0, a_peak = 0.0;
    for (int k = 0; k < 100000; ++k) {
      s.sample(s.period_s * k / 100000, r);
      v_peak = std::max(v_peak, r.velocity.cwiseAbs().maxCoeff());
      a_peak = std::max(a_peak, r.acceleration.cwiseAbs().maxCoeff());
    }
    for (const double f : {0.98, 0.999}) {
      int joint = -1;
      EXPECT_EQ(control::check_series(s, lo, hi, limits(f * v_peak, 1e9, 2), 256, joint), control::SeriesCheck::kVelocity) << f;
      EXPECT_EQ(control::check_series(s, lo, hi, limits(1e9, f * a_peak, 2), 256, joint), control::SeriesCheck::kAcceleration) << f;
    }
    int joint = -1;
    EXPECT_EQ(control::check_series(s, lo, hi, limits(1.05 * v_peak, 1.05 * a_peak, 2), 100000, joint), control::SeriesCheck::kOk);
  }
}

}  // namespace
}  // namespace motion::ident
