// The flexible-joint study: five laws at three stiffnesses (15 closed-loop runs of the study's
// scenario), and the physics the comparison must show, each computed from those runs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "tests/unit/control/flexible/flexible_runs.hpp"

namespace motion::control {
namespace {

class FlexibleStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (LawKind law : kFiveLaws) {
      for (double k : {200.0, 1000.0, 10000.0}) results_[{law, k}] = run(law, k);
    }
  }
  static const ScenarioResult& at(LawKind law, double k) { return results_.at({law, k}); }
  static std::map<std::pair<LawKind, double>, ScenarioResult> results_;
};
std::map<std::pair<LawKind, double>, ScenarioResult> FlexibleStudy::results_;

TEST_F(FlexibleStudy, ErrorFallsAsStiffnessRises) {
  // Below one count of a 19-bit encoder an error is not observable on the robot; there the exact
  // laws sit at the sampling floor, which a stiffer joint (less filtering of the zero-order
  // hold's ripple) raises. Above it the elastic error must fall with stiffness on both joints.
  const double observable = std::pow(2.0 * M_PI / 524288.0, 2);
  for (LawKind law : kFiveLaws) {
    SCOPED_TRACE(law_name(law));
    for (int j = 0; j < 2; ++j) {
      if (std::max(at(law, 200.0).mse[j], at(law, 10000.0).mse[j]) < observable) continue;
      EXPECT_GT(at(law, 200.0).mse[j], at(law, 10000.0).mse[j]) << "joint " << j + 1;
    }
    // Joint 1 carries the load and dominates; it and the total fall at every step.
    EXPECT_GT(at(law, 200.0).mse[0], at(law, 1000.0).mse[0]);
    EXPECT_GT(at(law, 1000.0).mse[0], at(law, 10000.0).mse[0]);
    EXPECT_GT(at(law, 200.0).mse.sum(), at(law, 1000.0).mse.sum());
    EXPECT_GT(at(law, 1000.0).mse.sum(), at(law, 10000.0).mse.sum());
  }
}

TEST_F(FlexibleStudy, FullStateLawsBeatMotorSideOnlyLaws) {
  for (double k : {200.0, 1000.0, 10000.0}) {
    for (int j = 0; j < 2; ++j) {
      const double full = std::max(at(LawKind::kPba, k).mse[j], at(LawKind::kBcd, k).mse[j]);
      const double motor_only = std::min(at(LawKind::kSgc, k).mse[j], at(LawKind::kEgc, k).mse[j]);
      EXPECT_LT(full, motor_only) << "K = " << k << " joint " << j + 1;
    }
  }
}

TEST_F(FlexibleStudy, NoLawReliesOnTorqueBeyondTheLimit) {
  // The law's demand before the clip (the applied torque is clipped, so it could not show it),
  // and how often the clip acted.
  const double limit = ScenarioConfig{}.torque_limit_nm;
  for (const auto& [key, r] : results_) {
    SCOPED_TRACE(std::string(law_name(key.first)) + " K = " + std::to_string(key.second));
    EXPECT_LE(r.max_demanded_torque_nm, limit);
    EXPECT_EQ(r.saturated_fraction, 0.0);
  }
}

}  // namespace
}  // namespace motion::control
