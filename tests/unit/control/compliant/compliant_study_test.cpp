// The compliant-sensor study's claims, each computed from its own runs (the same study
// `motion-sim compliant` prints): the free-motion error falls to a tenth within the
// iterations, and on the nominal case at every iteration down to its floor; the regressed filter halves
// the error on the unseen path; the force settles within 2 % and overshoots at most 20 %; and
// the printed form of eq. 2 loses where the object is compliant.
#include <gtest/gtest.h>

#include <algorithm>

#include "control/compliant/compliant_study.hpp"

namespace motion::control {
namespace {

class CompliantStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { result_ = new StudyResult(run_compliant_study(StudyOptions{})); }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static double value(const std::string& experiment, int iteration, const std::string& metric) {
    for (const StudyRow& r : result_->rows) {
      if (r.experiment == experiment && r.iteration == iteration && r.metric == metric) return r.value;
    }
    ADD_FAILURE() << "no row " << experiment << " " << iteration << " " << metric;
    return 0.0;
  }
  static StudyResult* result_;
};
StudyResult* CompliantStudy::result_ = nullptr;

TEST_F(CompliantStudy, CompletesWithEveryFitAccepted) {
  ASSERT_TRUE(result_->complete);
  for (const auto& n : result_->notes) EXPECT_EQ(n.find("poorly excited"), std::string::npos) << n;
}

TEST_F(CompliantStudy, EveryClaimHolds) {
  ASSERT_EQ(result_->claims.size(), 4u);
  for (const StudyClaim& c : result_->claims) EXPECT_TRUE(c.holds) << c.text << ": " << c.evidence;
}

TEST_F(CompliantStudy, NominalErrorFallsAtEveryIterationToItsFloor) {
  // The nominal case: the same cell, models and learning, with a sensor that only quantises
  // (1 um). The error falls at every iteration until it is within 0.1 % of the lowest it
  // reaches; there the quantisation moves it by less than that, either way.
  const StudyOptions o;
  double floor = 1e9;
  for (int j = 0; j <= o.tool_iterations; ++j) floor = std::min(floor, value("free_motion_noise_free", j, "rms_error_mm"));
  int checked = 0;
  for (int j = 1; j <= o.tool_iterations; ++j) {
    const double before = value("free_motion_noise_free", j - 1, "rms_error_mm");
    if (before <= 1.001 * floor) break;
    EXPECT_LT(value("free_motion_noise_free", j, "rms_error_mm"), before) << "iteration " << j;
    ++checked;
  }
  EXPECT_GE(checked, 2);
  EXPECT_LT(floor, 0.1 * value("free_motion_noise_free", 0, "rms_error_mm"));
}

TEST_F(CompliantStudy, RobotLevelLearnsToTrackWithoutDelay) {
  const StudyOptions o;
  EXPECT_LT(value("robot_level", o.robot_iterations, "rms_error_mm"), 0.1 * value("robot_level", 0, "rms_error_mm"));
}

TEST_F(CompliantStudy, PrintedEquationTwoMissesTheForceOnACompliantObject) {
  // Its fixed point is C_t / C_s f_d (control/compliant/pose_force_law.hpp): with the table's
  // believed compliance that is more than the 2 % the contact-scaled form holds.
  EXPECT_GT(value("force_control_eq2_as_printed", 0, "settling_error_pct"), value("force_control", 0, "settling_error_pct"));
}

}  // namespace
}  // namespace motion::control
