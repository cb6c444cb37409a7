// The report's predicted rigid-body error: the spread the estimate's covariance predicts is the
// spread a fit shows over independent noise realisations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/identification/fourier_excitation.hpp"
#include "control/identification/identify.hpp"
#include "control/identification/torque_validation.hpp"
#include "control/models/rnea.hpp"
#include "tools/motion-ident/report.hpp"

namespace motion::ident_tool {
namespace {

// A pendulum with friction, its torque exact plus white noise of `noise_nm`.
control::ChainModel pendulum() {
  control::ChainJointSpec s;
  s.name = "j1";
  s.link_name = "l1";
  s.axis = control::Vec3::UnitY();
  s.link.mass_kg = 2.0;
  s.link.com_m = control::Vec3(0.3, 0.0, 0.0);
  s.link.inertia_kgm2 = control::Mat3::Identity() * 0.02;
  s.friction.coulomb_nm = 0.4;
  s.friction.viscous_nm_s = 0.3;
  return control::ChainModel("pendulum", {s}, control::Vec3(0.0, 0.0, -9.81));
}

ident::Recording noisy_record(const control::ChainModel& model, double seconds, double noise_nm, std::uint64_t seed) {
  ident::FourierExcitation e;
  e.period_s = 4.0;
  e.a = Eigen::MatrixXd(1, 3);
  e.b = Eigen::MatrixXd(1, 3);
  e.a << 1.0, -0.5, 0.3;
  e.b << 0.4, 0.2, -0.6;
  e.offset_rad = control::JointVector::Zero(1);
  e.make_rest_at_start();
  ident::Recording r;
  r.joints = {"j1"};
  r.period_s = 1e-3;
  const auto rows = static_cast<Eigen::Index>(seconds / r.period_s);
  r.position_rad.resize(rows, 1);
  r.torque_nm.resize(rows, 1);
  control::ChainData data(model);
  control::JointVector q, qd, qdd, tau;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k) * r.period_s;
    e.sample(t, q, qd, qdd);
    r.position_rad(k, 0) = q[0];
    e.sample(t - 0.5 * r.period_s, q, qd, qdd);
    control::rnea(model, data, q, qd, qdd, tau);
    r.torque_nm(k, 0) = tau[0] + model.spec(0).friction.torque(qd[0]) + noise_nm * unit(rng);
    r.cycle.push_back(static_cast<std::uint64_t>(k));
    r.enabled.push_back(true);
  }
  r.torque_timing = ident::TorqueTiming::kMeasured;
  return r;
}

TEST(PredictedRigidError, IsTheSpreadOfTheErrorOverNoiseRealisations) {
  const control::ChainModel truth = pendulum();
  ident::IdentifyOptions options;
  options.terms.armature = false;
  constexpr int kRuns = 40;
  double squared = 0.0, predicted = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const ident::Identification id = ident::identify(truth, noisy_record(truth, 12.0, 0.5, 100 + run), options);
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
