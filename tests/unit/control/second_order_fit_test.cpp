// The step-response fit the free-space checks rely on, against exact responses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "control/analysis/second_order_fit.hpp"

namespace motion::control {
namespace {

TEST(SecondOrderStep, MatchesTheClosedFormsAndIsContinuousThroughCriticalDamping) {
  // ζ = 0: 1 − cos ωt; ζ = 1: 1 − e^{−ωt}(1 + ωt).
  EXPECT_NEAR(second_order_step(0.3, 10.0, 1e-12), 1.0 - std::cos(3.0), 1e-9);
  EXPECT_NEAR(second_order_step(0.3, 10.0, 1.0), 1.0 - std::exp(-3.0) * 4.0, 1e-12);
  for (double zeta : {1.0 - 1e-5, 1.0 + 1e-5}) {
    EXPECT_NEAR(second_order_step(0.3, 10.0, zeta), second_order_step(0.3, 10.0, 1.0), 1e-5);
  }
  EXPECT_EQ(second_order_step(-0.1, 10.0, 0.5), 0.0);
}

TEST(SecondOrderFit, RecoversTheParametersOfExactAndNoisyResponses) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (double zeta : {0.3, 0.7, 1.0, 1.6}) {
    for (double sigma : {0.0, 1.0}) {
      const double wn = 25.0, gain = 0.98;
      std::vector<double> t, y;
      for (int k = 1; k <= 1500; ++k) {
        t.push_back(k * 1e-3);
        y.push_back(gain * second_order_step(t.back(), wn, zeta) + sigma * noise(rng));
      }
      const SecondOrderFit fit = fit_second_order_step(t.data(), y.data(), t.size());
      ASSERT_TRUE(fit.converged) << zeta;
      const double tol = sigma == 0.0 ? 1e-6 : 5e-3;
      EXPECT_NEAR(fit.natural_frequency_rad_s, wn, tol * wn) << zeta;
      EXPECT_NEAR(fit.damping_ratio, zeta, tol * zeta) << zeta;
      EXPECT_NEAR(fit.gain, gain, tol) << zeta;
    }
  }
}

}  // namespace
}  // namespace motion::control
