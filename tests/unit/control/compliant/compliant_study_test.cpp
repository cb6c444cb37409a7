// The compliant-sensor study's claims, each computed from its own runs (the same study
// `motion-sim compliant` prints): the free-motion error falls to a tenth within the
// iterations, and on the nominal case at every iteration down to its floor; the regressed
// filter halves the error on the unseen path; the force settles within 2 %, where the
// compliances predict, and overshoots at most 20 %; the printed form of eq. 2 loses where the
// object is compliant. One test, so that the study runs once.
#include <gtest/gtest.h>

#include <string>

#include "control/compliant/compliant_study.hpp"

namespace motion::control {
namespace {

TEST(CompliantStudy, EveryFitIsAcceptedAndEveryClaimHolds) {
  const StudyOptions options;
  const StudyResult result = run_compliant_study(options);
  auto value = [&](const std::string& experiment, int iteration, const std::string& metric) {
    for (const StudyRow& r : result.rows) {
      if (r.experiment == experiment && r.iteration == iteration && r.metric == metric) return r.value;
    }
    ADD_FAILURE() << "no row " << experiment << " " << iteration << " " << metric;
    return 0.0;
  };

  ASSERT_TRUE(result.complete);
  for (const auto& n : result.notes) EXPECT_EQ(n.find("poorly excited"), std::string::npos) << n;
  ASSERT_EQ(result.claims.size(), 6u);
  for (const StudyClaim& c : result.claims) EXPECT_TRUE(c.holds) << c.text << ": " << c.evidence;

  // The robot level learns to track q_d without the servo's delay and lag.
  EXPECT_LT(value("robot_level", options.robot_iterations, "rms_error_mm"), 0.1 * value("robot_level", 0, "rms_error_mm"));
  // The printed form of eq. 2 settles at C_t / C_s f_d (control/compliant/pose_force_law.hpp):
  // with the table's believed compliance, further from f_d than the contact-scaled form.
  EXPECT_GT(value("force_control_eq2_as_printed", 0, "settling_error_pct"), value("force_control", 0, "settling_error_pct"));
}

}  // namespace
}  // namespace motion::control
