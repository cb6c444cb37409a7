// The banded information filter against a dense solve of the same least-squares problem, and
// eq. 7's correction: on an exact model one correction removes the error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "control/compliant/command_correction.hpp"
#include "control/compliant/information_filter.hpp"
#include "control/compliant/learning_loop.hpp"
#include "control/models/spatial.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::control {
namespace {

Eigen::MatrixXd random_matrix(Eigen::Index r, Eigen::Index c, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index j = 0; j < c; ++j) {
    for (Eigen::Index i = 0; i < r; ++i) m(i, j) = n(rng);
  }
  return m;
}

TEST(BandedInformationFilter, EqualsADenseSolveOnASmallCase) {
  std::mt19937_64 rng(42);
  const Eigen::Index p = 2, blocks = 12, w = 3, rows = 3;
  const double prior = 0.05;
  BandedInformationFilter filter(p, blocks, w);
  filter.reset(prior);
  // The same observations stacked densely: Σ ‖W^½ (z_k − M_k x)‖² + λ‖x‖².
  Eigen::MatrixXd dense_info = prior * Eigen::MatrixXd::Identity(p * blocks, p * blocks);
  Eigen::VectorXd dense_vec = Eigen::VectorXd::Zero(p * blocks);
  for (Eigen::Index k = 0; k < blocks + 2; ++k) {  // windows running past both ends
    std::vector<Eigen::MatrixXd> h;
    for (Eigen::Index j = 0; j <= w; ++j) h.push_back(random_matrix(rows, p, rng));
    const Eigen::VectorXd z = random_matrix(rows, 1, rng);
    const Eigen::MatrixXd a = random_matrix(rows, rows, rng);
    const Eigen::MatrixXd weight = a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(rows, rows);
    filter.add_observation(k, h, z, weight);
    Eigen::MatrixXd row = Eigen::MatrixXd::Zero(rows, p * blocks);
    for (Eigen::Index j = 0; j <= w; ++j) {
      if (k - j >= 0 && k - j < blocks) row.middleCols((k - j) * p, p) = h[static_cast<std::size_t>(j)];
    }
    dense_info += row.transpose() * weight * row;
    dense_vec += row.transpose() * weight * z;
  }
  // Y is banded: nothing outside p(w + 1) − 1 sub-diagonals.
  for (Eigen::Index i = 0; i < p * blocks; ++i) {
    for (Eigen::Index j = 0; j < p * blocks; ++j) {
      EXPECT_NEAR(filter.information(i, j), dense_info(i, j), 1e-12) << i << "," << j;
      if (std::abs(i - j) > p * (w + 1) - 1) {
        EXPECT_EQ(dense_info(i, j), 0.0);
      }
    }
  }
  Eigen::VectorXd x;
  ASSERT_TRUE(filter.solve(x));
  const Eigen::VectorXd expected = dense_info.ldlt().solve(dense_vec);
  EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1e-3);  // a non-trivial answer
}

TEST(BandedInformationFilter, SolvesALongSequenceInBandStorageWithoutAllocating) {
  // 3 × 20 000 unknowns: a dense information matrix would take 29 GB, more than this machine
  // has, so the solve can only succeed in band storage. Its answer is checked against the
  // normal equations Y x = y, evaluated from the band; the solve itself never allocates.
  std::mt19937_64 rng(7);
  const Eigen::Index p = 3, blocks = 20000, w = 4;
  BandedInformationFilter filter(p, blocks, w);
  filter.reset(1e-6);
  std::vector<Eigen::MatrixXd> h;
  for (Eigen::Index j = 0; j <= w; ++j) h.push_back(random_matrix(p, p, rng));
  h[0] += 4.0 * Eigen::MatrixXd::Identity(p, p);
  filter.add_stationary_observations(h, random_matrix(p, blocks, rng), Eigen::MatrixXd::Identity(p, p));
  const Eigen::Index n = p * blocks, kd = p * (w + 1) - 1;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  test::arm_alloc_trap();
  const bool ok = filter.solve(x);
  EXPECT_EQ(test::disarm_alloc_trap(), 0u);
  ASSERT_TRUE(ok);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double yx = 0.0;
    for (Eigen::Index j = std::max<Eigen::Index>(0, i - kd); j <= std::min<Eigen::Index>(n - 1, i + kd); ++j) {
      yx += filter.information(i, j) * x[j];
    }
    worst = std::max(worst, std::abs(yx - filter.information_vector()[i]));
  }
  EXPECT_LT(worst, 1e-9 * filter.information_vector().cwiseAbs().maxCoeff());
}

TEST(BandedInformationFilter, RefusesAMatrixThatIsNotPositiveDefinite) {
  BandedInformationFilter filter(1, 4, 1);
  filter.reset(-1.0);
  Eigen::VectorXd x;
  EXPECT_FALSE(filter.solve(x));
}

/// A delayed, lagging FIR with a coupling: y(k+1) = Σ h_j u(k−j), h_j = (1 − a) a^(j−3) from
/// j = 3 (the B_i of the difference form are h_i; the truncated tail sits at lag 0). The
/// matrix of eq. 7 then has a near-zero diagonal: forward substitution would explode, the
/// least-squares solve does not.
ArxModel servo_like() {
  ArxModel m;
  m.selection = Eigen::Matrix3d::Identity();
  const double a = 0.6;
  for (int i = 1; i <= 16; ++i) {
    const double h = i < 3 ? 0.0 : (1.0 - a) * std::pow(a, i - 3);
    Eigen::Matrix3d b = h * Eigen::Matrix3d::Identity();
    b(0, 1) = 0.05 * h;
    m.b.push_back(b);
  }
  return m;
}

Eigen::MatrixXd smooth_path(Eigen::Index n) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = std::clamp((static_cast<double>(k) - 20.0) / 150.0, 0.0, 1.0);
    const double q = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    x.col(k) = Vec3(0.1, -0.05, 0.2) * q;
  }
  return x;
}

TEST(CommandCorrection, OneCorrectionOnAnExactModelRemovesTheError) {
  const ArxModel model = servo_like();
  const Eigen::MatrixXd target = smooth_path(260);
  const TestRun exact = [&](const Eigen::MatrixXd& u) { return model.simulate(u); };
  CorrectionOptions options;
  options.prior_information = 1e-12;
  const auto steps = learn_command(model, target, target, 1, exact, options);
  ASSERT_EQ(steps.size(), 2u);
  // The delay makes the first samples' error unreachable; the path starts at rest, so none.
  EXPECT_GT(steps[0].error_rms, 1e-3);
  EXPECT_LT(steps[1].error_rms, 1e-6 * steps[0].error_rms);
}

}  // namespace
}  // namespace motion::control
