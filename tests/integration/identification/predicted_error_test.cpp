// The report's predicted rigid-body error: the spread the estimate's covariance predicts is the
// spread a fit shows over independent noise realisations.
#include <gtest/gtest.h>

#include <cmath>

#include "control/identification/identify.hpp"
#include "control/identification/torque_validation.hpp"
#include "tests/unit/control/identification/pendulum_record.hpp"
#include "tools/motion-ident/report.hpp"

namespace motion::ident_tool {
namespace {

TEST(PredictedRigidError, IsTheSpreadOfTheErrorOverNoiseRealisations) {
  const control::ChainModel truth = ident::testing::pendulum_model();
  ident::IdentifyOptions options;
  options.terms.armature = false;
  constexpr int kRuns = 40;
  double squared = 0.0, predicted = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const ident::Identification id = ident::identify(truth, ident::testing::pendulum_record(truth, 12.0, 1.0, 0.5, 100 + run), options);
    const Eigen::MatrixXd rigid_true = ident::rigid_body_torque(truth, id.samples);
    const Eigen::MatrixXd rigid_fit = ident::rigid_body_torque(*id.model, id.samples);
    const double relative = (rigid_fit - rigid_true).norm() / rigid_true.norm();
    squared += relative * relative;
    predicted += predicted_rigid_error(id, truth, id.samples, rigid_true)[0];
  }
  const double measured_rms = std::sqrt(squared / kRuns);
  const double predicted_mean = predicted / kRuns;
  ASSERT_GT(measured_rms, 1e-4) << "the noise must show for the check to mean anything";
  // Forty realisations estimate an RMS to about ±11 % (1σ): within 35 %.
  EXPECT_NEAR(predicted_mean / measured_rms, 1.0, 0.35) << "predicted " << predicted_mean << ", measured " << measured_rms;
}

}  // namespace
}  // namespace motion::ident_tool
