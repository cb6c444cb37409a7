// From a recording to base parameters: the zero-phase filter against its closed form, NaN
// samples reported by cycle and kept out, the torque's half-cycle alignment, and refusals of
// data that cannot identify the model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "control/identification/fourier_excitation.hpp"
#include "control/identification/identification_error.hpp"
#include "control/identification/least_squares_fit.hpp"
#include "control/identification/physical_parameters.hpp"
#include "control/identification/zero_phase_filter.hpp"
#include "control/models/rnea.hpp"
#include "pendulum_record.hpp"
#include "random_chain.hpp"

namespace motion::ident {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ZeroPhaseLowPass, HasNoLagAndTheButterworthGainSquared) {
  const double fs = 1000.0, fc = 20.0;
  const ZeroPhaseLowPass filter(fc, fs);
  for (double f : {2.0, 20.0, 60.0}) {
    const Eigen::Index n = 8000;
    Eigen::MatrixXd x(n, 1);
    for (Eigen::Index k = 0; k < n; ++k) x(k, 0) = std::sin(2.0 * kPi * f * static_cast<double>(k) / fs);
    const Eigen::MatrixXd in = x;
    filter.apply(x);
    // Away from the ends the output is the input times |H|² = 1/(1 + (f/fc)⁴) (pre-warped
    // bilinear Butterworth: exact in tan(πf/fs)), in phase.
    const double ratio = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
    const double gain = 1.0 / (1.0 + std::pow(ratio, 4));
    double worst = 0.0;
    for (Eigen::Index k = 2000; k < 6000; ++k) worst = std::max(worst, std::abs(x(k, 0) - gain * in(k, 0)));
    EXPECT_LT(worst, 1e-6) << f << " Hz";
  }
}

// The pendulum of pendulum_record.hpp with its parameter layout (no armature).
struct Pendulum {
  control::ChainModel model = testing::pendulum_model();
  ParameterLayout layout{1, [] {
                           JointTerms t;
                           t.armature = false;
                           return t;
                         }()};

  Recording record(double seconds, double amplitude = 1.0) const { return testing::pendulum_record(model, seconds, amplitude); }
};

TEST(PrepareSamples, NanCyclesAreReportedAndNeverEnterTheFit) {
  const Pendulum p;
  Recording r = p.record(8.0);
  const std::uint64_t bad_cycle = r.cycle[3000];
  r.position_rad(3000, 0) = std::nan("");
  r.torque_nm(5000, 0) = std::numeric_limits<double>::infinity();
  SampleReport report;
  const IdentificationSamples s = prepare_samples(r, SampleOptions{}, report);
  ASSERT_EQ(report.nan_cycles.size(), 2u);
  EXPECT_EQ(report.nan_cycles[0], bad_cycle);
  EXPECT_EQ(report.nan_cycles[1], r.cycle[5000]);
  EXPECT_EQ(report.segments, 3u);
  EXPECT_TRUE(s.q.allFinite() && s.qd.allFinite() && s.qdd.allFinite() && s.tau.allFinite());
  // No sample within a filter's settling time of a bad cycle.
  const Eigen::Index edge = ZeroPhaseLowPass(cutoff_for(SampleOptions{}, 1e-3), 1000.0).settling_samples();
  for (std::uint64_t c : s.cycle) {
    for (std::uint64_t bad : report.nan_cycles) {
      EXPECT_GE(c > bad ? c - bad : bad - c, static_cast<std::uint64_t>(edge));
    }
  }
}

TEST(FitBaseParameters, NoiseFreePendulumDataGiveItsParameters) {
  const Pendulum p;
  SampleReport report;
  const IdentificationSamples s = prepare_samples(p.record(8.0), SampleOptions{}, report);
  ChainRegressor regressor(p.model, p.layout);
  const BaseParameters base = find_base_parameters(regressor);
  const BaseEstimate e = fit_base_parameters(regressor, base, s);
  const Eigen::VectorXd expected = base.from_full(parameters_of(p.model, p.layout));
  for (Eigen::Index k = 0; k < base.size(); ++k) {
    // The identification's bounds for noise-free data: the rigid-body terms within 0.5 %, the
    // friction terms (fc, fv, fo) within 5 % (of the Coulomb level for the offset).
    const bool friction = base.name(p.layout, k).front() == 'f';
    EXPECT_NEAR(e.base[k], expected[k], (friction ? 0.05 : 0.005) * (std::abs(expected[k]) + 0.05)) << base.name(p.layout, k);
  }
}

// Closed loop: the measured acceleration carries noise n_a, and the loop answers what it
// measures, so the torque carries c n_a, correlated with the regressor's acceleration column.
// Least squares takes that for inertia; instruments from the reference (which the noise never
// reaches) do not.
TEST(FitBaseParameters, InstrumentsFromTheReferenceRemoveTheClosedLoopBiasLeastSquaresHas) {
  const Pendulum p;
  SampleReport report;
  SampleOptions every;
  every.decimation = 1;  // many samples: the spread shrinks, the bias does not
  const IdentificationSamples exact = prepare_samples(p.record(60.0), every, report);
  ChainRegressor regressor(p.model, p.layout);
  const BaseParameters base = find_base_parameters(regressor);
  const Eigen::VectorXd truth = base.from_full(parameters_of(p.model, p.layout));
  IdentificationSamples noisy = exact;
  noisy.q_ref = exact.q;  // the arm on its reference, measured with noise
  noisy.qd_ref = exact.qd;
  noisy.qdd_ref = exact.qdd;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double reaction = -0.1, acceleration_noise = 0.5, torque_noise = 0.01;
  for (Eigen::Index k = 0; k < noisy.rows(); ++k) {
    const double na = acceleration_noise * unit(rng);
    noisy.qdd(k, 0) += na;
    noisy.tau(k, 0) += reaction * na + torque_noise * unit(rng);
  }
  FitOptions least_squares;
  least_squares.instruments = false;
  const BaseEstimate ls = fit_base_parameters(regressor, base, noisy, least_squares);
  const BaseEstimate iv = fit_base_parameters(regressor, base, noisy);
  Eigen::Index inertia = -1;
  for (Eigen::Index k = 0; k < base.size(); ++k) {
    if (base.name(p.layout, k) == "Iyy1") inertia = k;
  }
  ASSERT_GE(inertia, 0);
  // Least squares lands near I + c σ²/(σ² + var q̈): far outside its own spread.
  EXPECT_GT(std::abs(ls.base[inertia] - truth[inertia]), 10.0 * std::sqrt(ls.covariance(inertia, inertia)))
      << "least squares " << ls.base[inertia] << " for " << truth[inertia];
  for (Eigen::Index k = 0; k < base.size(); ++k) {
    EXPECT_LT(std::abs(iv.base[k] - truth[k]), 4.0 * std::sqrt(iv.covariance(k, k))) << base.name(p.layout, k);
  }
  EXPECT_LT(std::abs(iv.base[inertia] - truth[inertia]), 0.2 * std::abs(ls.base[inertia] - truth[inertia]));

  // Without noise the instruments are the regressor itself and both give the same estimate.
  IdentificationSamples clean = exact;
  clean.q_ref = exact.q;
  clean.qd_ref = exact.qd;
  clean.qdd_ref = exact.qdd;
  const BaseEstimate both = fit_base_parameters(regressor, base, clean);
  const BaseEstimate plain = fit_base_parameters(regressor, base, exact);
  EXPECT_LT((both.base - plain.base).norm(), 1e-9 * plain.base.norm());
}

TEST(FitBaseParameters, RefusesTooShortARecordWithItsConditionNumber) {
  const Pendulum p;
  SampleReport report;
  const IdentificationSamples s = prepare_samples(p.record(0.5), SampleOptions{}, report);
  ChainRegressor regressor(p.model, p.layout);
  const BaseParameters base = find_base_parameters(regressor);
  try {
    fit_base_parameters(regressor, base, s);
    FAIL() << "a half-second record was accepted";
  } catch (const IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("condition number"), std::string::npos) << e.what();
  }
}

TEST(FitBaseParameters, RefusesAPoorlyExcitedRecordWithItsConditionNumber) {
  const Pendulum p;
  SampleReport report;
  // Barely moving: gravity's two components and the friction terms cannot be told apart.
  const IdentificationSamples s = prepare_samples(p.record(8.0, 1e-3), SampleOptions{}, report);
  ChainRegressor regressor(p.model, p.layout);
  const BaseParameters base = find_base_parameters(regressor);
  try {
    fit_base_parameters(regressor, base, s);
    FAIL() << "a record without excitation was accepted";
  } catch (const IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find("poorly excited: regressor condition number"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motion::ident
