#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "control/estimation/filtered_difference.hpp"
#include "control/estimation/velocity_observer.hpp"
#include "control/models/two_link_arm.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::control {
namespace {

TEST(VelocityEstimation, ObserverBeatsTheFilteredDifferenceOnAQuantisedNoisyEncoder) {
  // The arm tracks a sinusoid under PD; a 14-bit encoder with 20 µrad of noise reads it at 1 kHz.
  TwoLinkArm plant_arm, observer_arm;
  RigidPlant plant(plant_arm, JointFriction{});
  const double dt = 1e-3;
  const double quantum = 2.0 * 3.141592653589793 / 16384.0;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 2e-5);
  FilteredDifference difference(2, 40.0, dt);
  VelocityObserver observer(observer_arm, VelocityObserverConfig{}, dt);
  plant.reset(JointVector::Zero(2), JointVector::Zero(2));
  difference.reset(JointVector::Zero(2));
  observer.reset(JointVector::Zero(2), JointVector::Zero(2));

  JointVector tau = JointVector::Zero(2), measured(2), g;
  double se_difference = 0.0, se_observer = 0.0;
  int samples = 0;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * dt;
    for (int s = 0; s < 4; ++s) plant.step(dt / 4.0, tau);
    for (Eigen::Index i = 0; i < 2; ++i) {
      measured[i] = quantum * std::round((plant.position()[i] + noise(rng)) / quantum);
    }
    difference.update(measured);
    observer.update(measured, tau);
    if (k >= 1000) {
      se_difference += (difference.velocity() - plant.velocity()).squaredNorm();
      se_observer += (observer.velocity() - plant.velocity()).squaredNorm();
      ++samples;
    }
    // PD on the observer's estimate plus gravity: the torque the observer is told about.
    plant_arm.gravity(observer.position(), g);
    const double r0 = 0.8 * std::sin(2.0 * t), r1 = 0.6 * std::sin(3.0 * t);
    tau[0] = 400.0 * (r0 - measured[0]) - 40.0 * observer.velocity()[0] + g[0];
    tau[1] = 100.0 * (r1 - measured[1]) - 10.0 * observer.velocity()[1] + g[1];
  }
  const double rms_difference = std::sqrt(se_difference / samples);
  const double rms_observer = std::sqrt(se_observer / samples);
  EXPECT_LT(rms_observer, rms_difference);
  RecordProperty("rms_difference", std::to_string(rms_difference));
  RecordProperty("rms_observer", std::to_string(rms_observer));
}

TEST(VelocityEstimation, FilteredDifferenceConvergesToAConstantVelocity) {
  // A ramp of slope 0.5 rad/s: the difference is exact, the filter converges geometrically.
  FilteredDifference f(1, 20.0, 1e-3);
  JointVector q = JointVector::Zero(1);
  f.reset(q);
  for (int k = 1; k <= 2000; ++k) {
    q[0] = 0.5 * k * 1e-3;
    f.update(q);
  }
  EXPECT_NEAR(f.velocity()[0], 0.5, 1e-9);
}

TEST(VelocityEstimation, TheFilteredDifferenceIsTheExactLowPassWhateverTheSampleSpacing) {
  // A ramp whose slope steps from 0 to v1 at t = 0, sampled at irregular (seeded) instants: every
  // difference is exactly v1, and the first-order low-pass of a step, solved exactly over each
  // interval, is v1 (1 − e^(−ωc t)) at every sample, independent of how the samples fall.
  const double fc = 30.0, v1 = 0.8;
  FilteredDifference g(1, fc, 1e-3);
  g.update(0, 0.0, 0.0);  // the first sample, at the kink
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> spacing(0.2e-3, 3e-3);
  double t = 0.0;
  const double omega_c = 2.0 * std::numbers::pi * fc;
  for (int k = 0; k < 200; ++k) {
    const double h = spacing(rng);
    t += h;
    g.update(0, v1 * t, h);
    ASSERT_NEAR(g.velocity()[0], v1 * (1.0 - std::exp(-omega_c * t)), 1e-12) << "sample " << k << " at " << t << " s";
  }
}

TEST(VelocityEstimation, AMissedSampleIsNotReadAsAChangeOfSpeed) {
  // Constant speed, one sample lost: the next difference spans two periods and stays exact.
  FilteredDifference f(1, 100.0, 1e-3);
  const double v = 0.5;
  f.update(0, 0.0, 0.0);
  for (int k = 1; k <= 500; ++k) f.update(0, v * k * 1e-3, 1e-3);
  const double before = f.velocity()[0];
  f.update(0, v * 502 * 1e-3, 2e-3);  // sample 501 never arrived
  EXPECT_NEAR(f.velocity()[0], before, 1e-12);
  EXPECT_NEAR(f.velocity()[0], v, 1e-9);
}

TEST(VelocityEstimation, BadSettingsAreRejected) {
  TwoLinkArm arm;
  VelocityObserverConfig too_fast;
  too_fast.bandwidth_rad_s = 2000.0;
  EXPECT_THROW(VelocityObserver(arm, too_fast, 1e-3), std::invalid_argument);
  VelocityObserverConfig negative;
  negative.bandwidth_rad_s = -1.0;
  EXPECT_THROW(VelocityObserver(arm, negative, 1e-3), std::invalid_argument);
  EXPECT_THROW(FilteredDifference(2, 0.0, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace motion::control
