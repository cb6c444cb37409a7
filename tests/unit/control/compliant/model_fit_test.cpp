// The least-squares fits: exact recovery of known FIR, IIR, preview-filter and tool-inertia
// models from noise-free data, and the refusal of problems without enough excitation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/compliant/model_fit.hpp"
#include "control/compliant/preview_filter.hpp"
#include "control/compliant/tool_inertia.hpp"

namespace motion::control {
namespace {

Eigen::MatrixXd white(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed, double sigma = 1e-3) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = n(rng);
  }
  return m;
}

/// A servo-like FIR: delay of 3 samples, then a decaying response, with small couplings.
ArxModel known_fir(int nb) {
  ArxModel m;
  m.selection = Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd coupling = white(3, 3, 7, 0.01);
  for (int i = 1; i <= nb; ++i) {
    const double w = i <= 3 ? 0.9 : 0.9 * std::exp(-0.4 * (i - 3));
    m.b.push_back(w * Eigen::Matrix3d::Identity() + coupling / i);
  }
  return m;
}

/// A stable, poorly damped IIR with matrix coefficients (the test checks the stability).
ArxModel known_iir() {
  ArxModel m;
  m.selection = Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd c = white(3, 3, 11, 0.02);
  m.a = {1.6 * Eigen::Matrix3d::Identity() + c, -0.95 * Eigen::Matrix3d::Identity(), 0.1 * Eigen::Matrix3d::Identity() - c,
         Eigen::Matrix3d::Zero() + 0.5 * c, -0.05 * Eigen::Matrix3d::Identity()};
  m.b = {0.2 * Eigen::Matrix3d::Identity() + c, -0.1 * Eigen::Matrix3d::Identity(), 0.3 * c, 0.05 * Eigen::Matrix3d::Identity()};
  return m;
}

double max_difference(const std::vector<Eigen::MatrixXd>& x, const std::vector<Eigen::MatrixXd>& y) {
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, (x[i] - y[i]).cwiseAbs().maxCoeff());
  return d;
}

TEST(ModelFit, FirIsRecoveredExactlyFromNoiseFreeData) {
  const ArxModel truth = known_fir(20);
  const Eigen::MatrixXd u = white(3, 1500, 1);
  const ModelFit fit = fit_fir({{u, truth.simulate(u)}}, 20, truth.selection);
  ASSERT_EQ(fit.status, FitStatus::kOk) << fit.describe();
  ASSERT_TRUE(fit.model.has_value());
  EXPECT_EQ(fit.model->na(), -1);
  EXPECT_LT(max_difference(fit.model->b, truth.b), 1e-9);
  EXPECT_LT(fit.condition_number, 100.0);  // white excitation: well conditioned
}

TEST(ModelFit, IirIsRecoveredExactlyFromNoiseFreeData) {
  const ArxModel truth = known_iir();
  // Stability: powers of the companion matrix die out (its spectral radius is below one).
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(15, 15);
  for (int i = 0; i < 5; ++i) companion.block(0, 3 * i, 3, 3) = truth.a[static_cast<std::size_t>(i)];
  companion.block(3, 0, 12, 12).setIdentity();
  Eigen::MatrixXd power = Eigen::MatrixXd::Identity(15, 15);
  for (int k = 0; k < 400; ++k) power = power * companion;
  ASSERT_LT(power.norm(), 1e-6);
  const Eigen::MatrixXd u = white(3, 2000, 2);
  const Eigen::MatrixXd y = truth.simulate(u);
  const ModelFit fit = fit_iir({{u.leftCols(1200), y.leftCols(1200)}, {u.rightCols(800), y.rightCols(800)}}, 4, 4,
                               truth.selection);
  ASSERT_EQ(fit.status, FitStatus::kOk) << fit.describe();
  EXPECT_LT(max_difference(fit.model->a, truth.a), 1e-8);
  EXPECT_LT(max_difference(fit.model->b, truth.b), 1e-8);
  // The fitted model predicts the same response.
  EXPECT_LT((fit.model->simulate(u) - y).cwiseAbs().maxCoeff(), 1e-8 * y.cwiseAbs().maxCoeff());
}

TEST(ModelFit, ConstantCommandIsRefusedWithItsConditionNumber) {
  const ArxModel truth = known_fir(20);
  const Eigen::MatrixXd u = Eigen::MatrixXd::Constant(3, 800, 0.1);
  const ModelFit fit = fit_fir({{u, truth.simulate(u)}}, 20, truth.selection);
  EXPECT_EQ(fit.status, FitStatus::kPoorlyExcited);
  EXPECT_FALSE(fit.model.has_value());
  EXPECT_TRUE(std::isinf(fit.condition_number));
  EXPECT_NE(fit.describe().find("condition number"), std::string::npos);
}

TEST(ModelFit, SingleSineIsTooLittleExcitationForTwentyTaps) {
  // One frequency per axis spans two directions of the 20 lagged differences: rank 6 of 60.
  const ArxModel truth = known_fir(20);
  Eigen::MatrixXd u(3, 1500);
  for (Eigen::Index k = 0; k < u.cols(); ++k) {
    for (int i = 0; i < 3; ++i) u(i, k) = 1e-3 * std::sin(0.05 * (i + 1) * static_cast<double>(k));
  }
  const ModelFit fit = fit_fir({{u, truth.simulate(u)}}, 20, truth.selection);
  EXPECT_EQ(fit.status, FitStatus::kPoorlyExcited);
  EXPECT_FALSE(fit.model.has_value());
  EXPECT_GT(fit.condition_number, kDefaultMaxCondition);
  EXPECT_NE(fit.describe().find("poorly excited"), std::string::npos);
}

TEST(ModelFit, TooFewSamplesAndMismatchedRecordsAreRefused) {
  const Eigen::MatrixXd u = white(3, 30, 3);
  EXPECT_EQ(fit_fir({{u, u}}, 20, Eigen::Matrix3d::Identity()).status, FitStatus::kTooFewSamples);
  EXPECT_EQ(fit_fir({{u, u.topRows(2)}}, 20, Eigen::Matrix3d::Identity()).status, FitStatus::kShapeMismatch);
  Eigen::MatrixXd bad = white(3, 300, 4);
  bad(1, 100) = std::nan("");
  EXPECT_EQ(fit_fir({{bad, bad}}, 5, Eigen::Matrix3d::Identity()).status, FitStatus::kNonFinite);
}

TEST(PreviewFilter, IsRecoveredExactlyAndAppliesTheSameSampleByWindow) {
  PreviewFilter truth = PreviewFilter::identity(3, 4, 9);
  const Eigen::MatrixXd c = white(3, 3, 5, 0.05);
  for (std::size_t s = 0; s < truth.gain.size(); ++s) {
    truth.gain[s] = (0.1 / (1.0 + static_cast<double>(s))) * Eigen::Matrix3d::Identity() + c;
  }
  const Eigen::MatrixXd desired = white(3, 900, 6);
  const Eigen::MatrixXd command = truth.apply(desired);
  const FilterFit fit = fit_preview_filter({{desired, command}}, 4, 9);
  ASSERT_EQ(fit.status, FitStatus::kOk) << fit.describe();
  EXPECT_LT(max_difference(fit.filter->gain, truth.gain), 1e-10);
  // The RT form gives the same sample as the offline one (away from the held ends).
  JointVector out;
  for (Eigen::Index k : {10, 400, 880}) {
    truth.apply_window(desired.middleCols(k - 4, 14), out);
    EXPECT_LT((out - command.col(k)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(ModelFit, PerAxisFirRecoversEachAxisOwnResponse) {
  // Six decoupled axes, each its own FIR: the per-axis fit recovers every tap exactly.
  const int nb = 12;
  ArxModel truth;
  truth.selection = Eigen::MatrixXd::Identity(6, 6);
  for (int i = 1; i <= nb; ++i) {
    Eigen::VectorXd d(6);
    for (int a = 0; a < 6; ++a) d[a] = (0.2 + 0.1 * a) * std::exp(-0.3 * i * (1.0 + 0.2 * a));
    truth.b.push_back(d.asDiagonal());
  }
  const Eigen::MatrixXd u = white(6, 1200, 21);
  const ModelFit fit = fit_fir_per_axis({{u, truth.simulate(u)}}, nb);
  ASSERT_EQ(fit.status, FitStatus::kOk) << fit.describe();
  EXPECT_LT(max_difference(fit.model->b, truth.b), 1e-10);
  // A constant axis gives its own fit nothing to go on: the whole fit is refused.
  Eigen::MatrixXd still = u;
  still.row(4).setConstant(0.1);
  EXPECT_FALSE(fit_fir_per_axis({{still, truth.simulate(still)}}, nb).model.has_value());
}

TEST(PreviewFilter, PerAxisFitRecoversDiagonalGains) {
  PreviewFilter truth = PreviewFilter::identity(6, 0, 10);
  for (std::size_t s = 0; s < truth.gain.size(); ++s) {
    Eigen::VectorXd d(6);
    for (int a = 0; a < 6; ++a) d[a] = (0.05 + 0.02 * a) / (1.0 + static_cast<double>(s));
    truth.gain[s] = d.asDiagonal();
  }
  const Eigen::MatrixXd desired = white(6, 800, 23);
  const FilterFit fit = fit_preview_filter_per_axis({{desired, truth.apply(desired)}}, 0, 10);
  ASSERT_EQ(fit.status, FitStatus::kOk) << fit.describe();
  EXPECT_LT(max_difference(fit.filter->gain, truth.gain), 1e-10);
}

TEST(PreviewFilter, ARampAloneCannotDetermineItsTaps) {
  // On a constant-velocity ramp every difference x(k+i) − x(k) is i times the same vector.
  Eigen::MatrixXd ramp(3, 500);
  for (Eigen::Index k = 0; k < 500; ++k) ramp.col(k) = Vec3(1e-3, 2e-3, -1e-3) * static_cast<double>(k);
  const FilterFit fit = fit_preview_filter({{ramp, ramp}}, 0, 30);
  EXPECT_EQ(fit.status, FitStatus::kPoorlyExcited);
  EXPECT_FALSE(fit.filter.has_value());
}

TEST(ToolInertia, IsRecoveredExactlyFromQuasiStaticData) {
  // x_a polynomial-and-sine; s = s₀ + G ẍ holds for the window-averaged quantities exactly when
  // the acceleration is the second difference: build s from the same discrete relation.
  const double t = 0.004;
  const int span = 5;
  const Eigen::Index n = 1200;
  Eigen::MatrixXd x(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = t * static_cast<double>(k);
    x.col(k) = Vec3(0.1 * std::sin(2.0 * s), 0.05 * std::sin(3.1 * s + 0.3), 0.08 * std::cos(1.3 * s) + 0.01 * s * s);
  }
  Mat63 g = white(6, 3, 8, 1e-4);
  Vec6 rest = white(6, 1, 9, 1e-3);
  Eigen::MatrixXd disp = Eigen::MatrixXd::Zero(6, n);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const Vec3 a = (x.col(k + 1) - 2.0 * x.col(k) + x.col(k - 1)) / (t * t);
    disp.col(k) = rest + g * a;
  }
  const ToolInertiaFit fit = fit_tool_inertia(x.middleCols(1, n - 2), disp.middleCols(1, n - 2), t, span);
  ASSERT_EQ(fit.status, FitStatus::kOk) << fit.describe();
  EXPECT_LT((fit.inertia->acceleration_gain - g).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((fit.inertia->rest - rest).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ToolInertia, WindowedAccelerationIsExactForConstantAccelerationAndBlindToItsPeriod) {
  const double t = 0.004;
  WindowedAcceleration a(5, t);
  a.reset(Vec3::Zero());
  const Vec3 accel(0.3, -1.2, 2.0);
  Vec3 out = Vec3::Zero();
  for (int k = 1; k <= 30; ++k) out = a.update(0.5 * accel * (k * t) * (k * t));
  EXPECT_LT((out - accel).norm(), 1e-9);
  // A vibration whose period is the window's half-width cancels exactly: that is what keeps
  // the arm's vibration out of the quasi-static prediction.
  WindowedAcceleration b(5, t);
  b.reset(Vec3::Zero());
  for (int k = 1; k <= 30; ++k) out = b.update(Vec3::Constant(1e-5 * std::sin(2.0 * M_PI * k / 5.0)));
  EXPECT_LT(out.norm(), 1e-12);
}

TEST(ToolInertia, ARunThatNeverAcceleratesAnAxisIsRefused) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, 600);
  for (Eigen::Index k = 0; k < 600; ++k) x(0, k) = 0.1 * std::sin(0.01 * static_cast<double>(k));
  const ToolInertiaFit fit = fit_tool_inertia(x, Eigen::MatrixXd::Zero(6, 600), 0.004, 5);
  EXPECT_EQ(fit.status, FitStatus::kPoorlyExcited);
  EXPECT_FALSE(fit.inertia.has_value());
}

}  // namespace
}  // namespace motion::control
