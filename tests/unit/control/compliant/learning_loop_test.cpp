// The iterative learning loops on a plant that differs from their model: the error falls at
// every iteration (the nominal case), and the robot level's regressed filter tracks a
// trajectory it was not trained on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "control/compliant/learning_loop.hpp"
#include "control/models/spatial.hpp"

namespace motion::control {
namespace {

/// A servo: `delay` samples of dead time, then a first-order lag with pole `a`, truncated to
/// `taps` samples. In absolute form y(k+1) = Σ h_j u(k−j) with h_j = (1 − a) a^(j−d) from j = d;
/// the difference form's B_i are the h_i (i ≥ 1), whatever the truncation leaves goes to lag 0.
/// `coupling` feeds axis x into z dynamically (no static coupling: at rest y = u).
ArxModel lag_fir(int delay, double a, int taps, double coupling) {
  ArxModel m;
  m.selection = Eigen::Matrix3d::Identity();
  for (int i = 1; i <= taps; ++i) {
    const double h = i < delay ? 0.0 : (1.0 - a) * std::pow(a, i - delay);
    Eigen::Matrix3d b = h * Eigen::Matrix3d::Identity();
    b(2, 0) = coupling * h;
    m.b.push_back(b);
  }
  return m;
}

Eigen::MatrixXd quintic_moves(Eigen::Index n, const Vec3& amplitude, double start, double length) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = std::clamp((static_cast<double>(k) - start) / length, 0.0, 1.0);
    x.col(k) = amplitude * (s * s * s * (10.0 - 15.0 * s + 6.0 * s * s));
  }
  return x;
}

TEST(LearningLoop, CommandErrorFallsAtEveryIterationDespiteModelError) {
  const ArxModel plant = lag_fir(3, 0.8, 40, 0.03);
  const ArxModel model = lag_fir(3, 0.72, 20, 0.0);  // a faster lag, truncated, no coupling
  const Eigen::MatrixXd target = quintic_moves(400, Vec3(0.1, 0.05, -0.08), 30.0, 120.0);
  const TestRun run = [&](const Eigen::MatrixXd& u) { return plant.simulate(u); };
  const auto steps = learn_command(model, target, target, 8, run, CorrectionOptions{});
  ASSERT_EQ(steps.size(), 9u);
  for (std::size_t j = 1; j < steps.size(); ++j) {
    EXPECT_LT(steps[j].error_rms, steps[j - 1].error_rms) << "iteration " << j;
  }
  EXPECT_LT(steps.back().error_rms, 0.01 * steps.front().error_rms);
}

TEST(LearningLoop, ADivergingLearningKeepsWhatItStartedFromAndAConvergingOneItsLast) {
  const ArxModel plant = lag_fir(3, 0.8, 40, 0.03);
  const Eigen::MatrixXd target = quintic_moves(400, Vec3(0.1, 0.05, -0.08), 30.0, 120.0);
  const TestRun run = [&](const Eigen::MatrixXd& u) { return plant.simulate(u); };
  const auto converging = learn_command(lag_fir(3, 0.72, 20, 0.0), target, target, 6, run, CorrectionOptions{});
  ASSERT_LT(converging.back().error_rms, converging.front().error_rms);
  EXPECT_EQ(least_error_step(converging), converging.size() - 1);
  // A model three times too weak (its static gain S too: the form fixes it at S): every
  // correction is three times too large, |1 − G/Ĝ| = 2, and the error grows at every run.
  ArxModel weak = plant;
  weak.selection /= 3.0;
  for (Eigen::MatrixXd& b : weak.b) b /= 3.0;
  const auto diverging = learn_command(weak, target, target, 6, run, CorrectionOptions{});
  ASSERT_EQ(diverging.size(), 7u);
  ASSERT_GT(diverging.back().error_rms, diverging.front().error_rms);
  EXPECT_EQ(least_error_step(diverging), 0u);
  EXPECT_EQ(least_error_step({}), 0u);
}

TEST(LearningLoop, RegressedRobotFilterTracksAnUntrainedTrajectoryWithoutDelay) {
  const ArxModel plant = lag_fir(3, 0.8, 40, 0.0);
  const ArxModel model = lag_fir(3, 0.75, 20, 0.0);
  // Training: quintics of three lengths and directions, and a random motion that starts and
  // ends at rest, so that every tap of every axis is excited (smooth paths alone leave the 30
  // lagged differences nearly dependent).
  std::vector<Eigen::MatrixXd> training = {quintic_moves(420, Vec3(0.1, -0.07, 0.05), 20.0, 40.0),
                                           quintic_moves(420, Vec3(-0.05, 0.1, 0.08), 20.0, 80.0),
                                           quintic_moves(420, Vec3(0.08, 0.06, -0.1), 20.0, 160.0)};
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, 1e-2);
  Eigen::MatrixXd dither = Eigen::MatrixXd::Zero(3, 600);
  for (Eigen::Index k = 40; k < 560; ++k) {
    for (int i = 0; i < 3; ++i) dither(i, k) = noise(rng);
  }
  training.push_back(dither);
  const TestRun run = [&](const Eigen::MatrixXd& u) { return plant.simulate(u); };
  const FilterLearning learned = learn_preview_filter(model, training, 0, 30, 5, run, CorrectionOptions{});
  ASSERT_TRUE(learned.ok) << learned.steps.back().next.describe();
  // Monotone until the error is a thousandth of the delay's: there the regression's own
  // residual (the finite filter fitted over four records at once) is what is left.
  const double start = learned.steps.front().error_rms[0];
  for (std::size_t j = 1; j < learned.steps.size() && learned.steps[j - 1].error_rms[0] > 1e-3 * start; ++j) {
    EXPECT_LT(learned.steps[j].error_rms[0], learned.steps[j - 1].error_rms[0]) << "iteration " << j;
  }
  EXPECT_LT(learned.steps.back().error_rms[0], 1e-2 * start);
  const Eigen::MatrixXd unseen = quintic_moves(400, Vec3(-0.06, 0.12, 0.09), 50.0, 100.0);
  const double without = rms(unseen - plant.simulate(unseen));
  const double with = rms(unseen - plant.simulate(learned.filter.apply(unseen)));
  EXPECT_LT(with, 0.05 * without);
}

}  // namespace
}  // namespace motion::control
