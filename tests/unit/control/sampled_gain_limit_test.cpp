// The gain limit of the sensorless impedance against its defining property: the modes of
// Λ⁻¹K_eff (and Λ⁻¹B_eff) are those of Λ⁻¹K capped at the bound, and nothing changes below it.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "control/laws/sampled_gain_limit.hpp"

namespace motion::control {
namespace {

TaskMatrix random_inverse_inertia(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TaskMatrix a(6, 6);
  for (Eigen::Index i = 0; i < 6; ++i) {
    for (Eigen::Index j = 0; j < 6; ++j) a(i, j) = u(rng);
  }
  TaskMatrix li = a * a.transpose();
  li.diagonal().array() += 0.1;
  li.bottomRightCorner<3, 3>() *= 50.0;  // light rotations, as on a wrist
  return li;
}

TaskVector sorted_modes(const TaskMatrix& lambda_inverse, const TaskMatrix& gain) {
  Eigen::EigenSolver<TaskMatrix> es(lambda_inverse * gain);
  TaskVector d = es.eigenvalues().real();
  std::sort(d.data(), d.data() + d.size());
  return d;
}

TEST(SampledGainLimit, CapsTheFastModesAndKeepsTheOthers) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const TaskMatrix li = random_inverse_inertia(rng);
    TaskVector k(6), b(6);
    k << 2000, 1500, 2500, 40, 60, 50;
    b << 100, 80, 120, 2, 3, 2.5;
    const double bound = 100.0;
    SampledGainLimit limit(6);
    limit.compute(k, b, li, bound);
    TaskMatrix kd = k.asDiagonal(), bd = b.asDiagonal();
    const TaskVector before = sorted_modes(li, kd), after = sorted_modes(li, limit.stiffness());
    for (Eigen::Index j = 0; j < 6; ++j) {
      EXPECT_NEAR(after[j], std::min(before[j], bound * bound), 1e-8 * before[j]);
    }
    const TaskVector b_before = sorted_modes(li, bd), b_after = sorted_modes(li, limit.damping());
    for (Eigen::Index j = 0; j < 6; ++j) {
      EXPECT_NEAR(b_after[j], std::min(b_before[j], bound), 1e-8 * b_before[j]);
    }
    EXPECT_EQ(limit.limited(), before[5] > bound * bound || b_before[5] > bound);
    EXPECT_LT((limit.stiffness() - limit.stiffness().transpose()).norm(), 1e-9 * k.norm());
  }
}

TEST(SampledGainLimit, BelowTheBoundTheGainsAreExactlyTheGivenOnes) {
  std::mt19937_64 rng(9);
  const TaskMatrix li = random_inverse_inertia(rng);
  TaskVector k(6), b(6);
  k << 20, 15, 25, 0.4, 0.6, 0.5;
  b << 1, 0.8, 1.2, 0.02, 0.03, 0.025;
  SampledGainLimit limit(6);
  limit.compute(k, b, li, 1e4);
  EXPECT_FALSE(limit.limited());
  const TaskMatrix kd = k.asDiagonal(), bd = b.asDiagonal();
  EXPECT_EQ(limit.stiffness(), kd);
  EXPECT_EQ(limit.damping(), bd);
}

}  // namespace
}  // namespace motion::control
