// The robot level's model order, chosen by the learning band each candidate leaves on a
// measured response: a servo whose response rings longer than the FIR's taps gets output terms,
// and one the FIR holds keeps the FIR (ties go to the lower order).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "control/compliant/robot_model_choice.hpp"

namespace motion::control {
namespace {

constexpr double kPeriod = 0.004;

Eigen::MatrixXd white(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1e-3);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = n(rng);
  }
  return m;
}

std::string lines(const RobotModelChoice& c) {
  std::string s;
  for (const std::string& l : c.describe()) s += l + "\n";
  return s;
}

/// The exact response of `truth` at every component of `ms`: what a noise-free measurement gives.
std::vector<Eigen::MatrixXcd> exact_response(const ArxModel& truth, const Multisine& ms) {
  std::vector<Eigen::MatrixXcd> g;
  for (double f : ms.frequencies_hz) g.push_back(truth.frequency_response(f, kPeriod));
  return g;
}

/// Two axes, each a mode at `f_hz` damped at `zeta` behind one sample of delay:
/// y(k+1) = a₁ y(k) + a₂ y(k−1) + (1 − a₁ − a₂) u(k − 1), the poles r e^{±jθ} (r < 1: stable).
ArxModel ringing_servo(double f_hz, double zeta) {
  const double w = 2.0 * M_PI * f_hz;
  const double r = std::exp(-zeta * w * kPeriod);
  const double theta = w * kPeriod * std::sqrt(1.0 - zeta * zeta);
  ArxModel m;
  m.selection = Eigen::Matrix2d::Identity();
  m.a = {2.0 * r * std::cos(theta) * Eigen::Matrix2d::Identity(), -r * r * Eigen::Matrix2d::Identity()};
  // In the model's form y(k+1) = u(k) + B_1 (u(k−1) − u(k)) + Σ A_i (y(k−i) − u(k)), B_1 = 1 − a₁ − a₂
  // cancels u(k) and leaves the delayed input.
  const double gain = 1.0 - 2.0 * r * std::cos(theta) + r * r;
  m.b = {gain * Eigen::Matrix2d::Identity()};
  return m;
}

TEST(RobotModelChoice, AResponseThatRingsPastTheFirsTapsGetsOutputTerms) {
  // 8 Hz at 3 % damping decays over 1/(ζω) = 0.66 s, eight times the 20 taps' 80 ms.
  const ArxModel truth = ringing_servo(8.0, 0.03);
  const Eigen::MatrixXd u = white(2, 4000, 3);
  const Multisine ms = default_multisine(kPeriod);
  const RobotModelChoice c =
      choose_robot_model({{u, truth.simulate(u)}}, 20, 3, false, ms, exact_response(truth, ms), 0.5, kPeriod);
  ASSERT_TRUE(c.ok()) << lines(c);
  ASSERT_EQ(c.candidates.size(), 5u);  // the FIR, n_a = 0 … 3
  const RobotModelCandidate& fir = c.candidates.front();
  EXPECT_EQ(fir.na, -1);
  EXPECT_GT(fir.first_divergent_hz, 0.0) << "the FIR is wrong somewhere: " << lines(c);
  // The truth has A_0 and A_1: n_a = 1 recovers it exactly, so its band is the whole measured one.
  EXPECT_GE(c.best().na, 1) << lines(c);
  EXPECT_DOUBLE_EQ(c.best().cutoff_hz, ms.frequencies_hz.back()) << lines(c);
  EXPECT_LT(fir.cutoff_hz, c.best().cutoff_hz);
  EXPECT_LT(c.best().first_divergent_hz, 0.0) << "the chosen model is right at every measured frequency";
}

TEST(RobotModelChoice, AResponseTheFirHoldsKeepsTheFir) {
  // A short, well damped response: 5 taps. The FIR recovers it exactly, so its band is the whole
  // measured one; the output terms only add columns that noise-free data make dependent (those
  // fits are refused), and none can leave a wider band.
  ArxModel truth;
  truth.selection = Eigen::Matrix2d::Identity();
  for (int i = 1; i <= 5; ++i) truth.b.push_back(std::exp(-0.7 * i) * Eigen::Matrix2d::Identity());
  const Eigen::MatrixXd u = white(2, 4000, 5);
  const Multisine ms = default_multisine(kPeriod);
  const RobotModelChoice c =
      choose_robot_model({{u, truth.simulate(u)}}, 20, 2, false, ms, exact_response(truth, ms), 0.5, kPeriod);
  ASSERT_TRUE(c.ok()) << lines(c);
  EXPECT_EQ(c.best().na, -1) << lines(c);
  EXPECT_DOUBLE_EQ(c.best().cutoff_hz, ms.frequencies_hz.back()) << lines(c);
  for (const RobotModelCandidate& k : c.candidates) EXPECT_LE(k.cutoff_hz, c.best().cutoff_hz) << lines(c);
}

TEST(RobotModelChoice, NoRecordsNoChoice) {
  const Multisine ms = default_multisine(kPeriod);
  const RobotModelChoice c = choose_robot_model({}, 20, 2, false, ms, {}, 0.5, kPeriod);
  EXPECT_FALSE(c.ok());
}

}  // namespace
}  // namespace motion::control
