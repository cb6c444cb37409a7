// The study's measured mode: each law gets the sensors it needs (quantised, noisy encoders and
// torque sensors) through the model-based observer instead of the true state. The observer must
// converge from a wrong start as fast as its poles say, to the floor its sensors allow, and the
// laws must track nearly as well as on the true state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "control/flexible/flexible_scenario.hpp"
#include "tests/unit/control/flexible/flexible_runs.hpp"

namespace motion::control {
namespace {

constexpr double kStiffness = 1000.0;

ScenarioConfig measured_config() {
  ScenarioConfig cfg;
  cfg.stiffness_nm_per_rad = kStiffness;
  cfg.measured = true;
  return cfg;
}

double count_rad(double counts_per_rev) { return 2.0 * std::numbers::pi / counts_per_rev; }

// A converged estimate's error, in closed form. Each position the observer corrects gets an
// alpha-beta correction, α = l1 = 1 − λ², β = l2 T = (1 − λ)², on a measurement whose error has
// a mean (the encoder floors: −½ count) and a variance (σ² of the noise plus 1/12 count² of the
// quantisation; through a torque sensor, K⁻¹ times its σ and LSB on top). The model is exact,
// so the estimate's error is the measurement's mean plus its noise times the filter's variance
// reduction factor (Kalata): VRF = (2α² + 2β − 3αβ) / (α (4 − 2α − β)).
struct Floor {
  bool formed = false;  ///< the sensors give this side's position at all
  double mean_rad = 0.0, sigma_rad = 0.0;
};

Floor encoder_floor(double counts_per_rev, const SensorSpec& s) {
  const double c = count_rad(counts_per_rev);
  return {true, -0.5 * c, c * std::sqrt(s.encoder_noise_counts * s.encoder_noise_counts + 1.0 / 12.0)};
}

std::pair<Floor, Floor> floors(std::uint32_t sensors, const SensorSpec& s) {
  Floor theta, q;
  if (sensors & kMotorEncoder) theta = encoder_floor(s.motor_counts_per_rev, s);
  if (sensors & kLinkEncoder) q = encoder_floor(s.link_counts_per_rev, s);
  const double torque_sigma =
      std::sqrt(s.torque_noise_nm * s.torque_noise_nm + s.torque_resolution_nm * s.torque_resolution_nm / 12.0) / kStiffness;
  auto through_torque = [&](const Floor& other) { return Floor{true, other.mean_rad, std::hypot(other.sigma_rad, torque_sigma)}; };
  if ((sensors & kTorqueSensor) && theta.formed && !q.formed) q = through_torque(theta);
  if ((sensors & kTorqueSensor) && q.formed && !theta.formed) theta = through_torque(q);
  return {theta, q};
}

double steady_rms(const Floor& f, double lambda) {
  const double a = 1.0 - lambda * lambda, b = (1.0 - lambda) * (1.0 - lambda);
  const double vrf = (2.0 * a * a + 2.0 * b - 3.0 * a * b) / (a * (4.0 - 2.0 * a - b));
  return std::sqrt(f.mean_rad * f.mean_rad + vrf * f.sigma_rad * f.sigma_rad);
}

// How many cycles the observer's own design needs to bring an error (e_p, e_v) below `limit`:
// its noise-free error recursion for a double integrator, e ← (I − L C) A e, A = [1 T; 0 1],
// L = [l1; l2], C = [1 0], from the first correction on (the poles sit at z = λ, twice).
long cycles_to_converge(double lambda, double period_s, double e_p, double e_v, double limit) {
  const double l1 = 1.0 - lambda * lambda, l2 = (1.0 - lambda) * (1.0 - lambda) / period_s;
  auto correct = [&](double& p, double& v) {
    const double innovation = -p;  // measurement (0 error) minus estimate
    p += l1 * innovation;
    v += l2 * innovation;
  };
  correct(e_p, e_v);
  long k = 0, below = 0;
  while (below < 10) {  // ten cycles in a row below: it has settled, not crossed zero
    e_p += period_s * e_v;
    correct(e_p, e_v);
    ++k;
    below = std::abs(e_p) < limit ? below + 1 : 0;
  }
  return k;
}

double pick_theta(const EstimateError& e, int j) { return e.theta[j]; }
double pick_q(const EstimateError& e, int j) { return e.q[j]; }

// RMS of the error over cycles [from, to).
double rms(const std::vector<TraceSample>& trace, std::size_t from, std::size_t to, double (*pick)(const EstimateError&, int),
           int joint) {
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += std::pow(pick(trace[k].estimate_error, joint), 2);
  return std::sqrt(sum / static_cast<double>(to - from));
}

TEST(FlexibleMeasured, TheObserverConvergesFromAWrongStartAsFastAsItsPolesToItsSensorsFloor) {
  constexpr std::size_t kWindow = 20;  // cycles over which an RMS is judged
  for (LawKind law : kFiveLaws) {
    SCOPED_TRACE(law_name(law));
    ScenarioConfig cfg = measured_config();
    cfg.record = true;
    cfg.observer_start_error_rad = 0.01;   // 0.01 rad off on both sides
    cfg.observer_start_error_rad_s = 0.1;  // and 0.1 rad/s
    const ScenarioResult r = run_scenario(law, cfg);
    ASSERT_FALSE(r.diverged);
    ASSERT_GT(r.trace.size(), 1000u);
    const auto [theta, q] = floors(r.sensors, cfg.sensors);
    const double lambda = std::exp(-cfg.observer_bandwidth_rad_s * cfg.control_period_s);
    for (int j = 0; j < 2; ++j) {
      for (const auto& [side, pick, what] : {std::tuple{theta, &pick_theta, "motor position"}, std::tuple{q, &pick_q, "link position"}}) {
        if (!side.formed) continue;  // not given by this law's sensors, and not read by it
        const double floor_rms = steady_rms(side, lambda);
        // It started off by the injected error, so convergence is not a lucky start.
        EXPECT_GT(std::abs(pick(r.trace.front().estimate_error, j)), 10.0 * floor_rms) << what << " " << j + 1;
        // Where the sensors give both sides, within twice the time its poles take to the floor it
        // is there (within 3× its RMS over a window: the windows' own spread stays inside that),
        // and it stays there to the end of the run. Where they give one side (a motor encoder
        // alone), the spring couples that side's error to the link estimate the observer never
        // corrects, and the coupled error decays more slowly: then within a second.
        const bool both = theta.formed && q.formed;
        const auto converged = both ? static_cast<std::size_t>(2 * cycles_to_converge(lambda, cfg.control_period_s,
                                                                                      cfg.observer_start_error_rad,
                                                                                      cfg.observer_start_error_rad_s, floor_rms))
                                    : static_cast<std::size_t>(std::lround(1.0 / cfg.control_period_s));
        for (std::size_t k = converged; k + kWindow < r.trace.size(); k += kWindow) {
          ASSERT_LE(rms(r.trace, k, k + kWindow, pick, j), 3.0 * floor_rms) << what << " of joint " << j + 1 << " at cycle " << k;
        }
        // And that floor is the closed form's, to within the model's own coupling of the sides.
        const double got = rms(r.trace, converged, r.trace.size() - 1, pick, j);
        EXPECT_NEAR(got / floor_rms, 1.0, 0.3) << what << " of joint " << j + 1 << ": " << got << " rad RMS vs " << floor_rms;
      }
    }
  }
}

TEST(FlexibleMeasured, MeasuredTrackingStaysWithinAStatedFactorOfTheIdeal) {
  // Rule: with sensors and the observer, each joint's MSE is at most twice the ideal one, or,
  // where the ideal lies below the link encoder's resolution, at most a few counts² (what the
  // encoder itself cannot resolve).
  const SensorSpec spec;
  const double resolution2 = std::pow(3.0 * count_rad(spec.link_counts_per_rev), 2);
  for (LawKind law : kFiveLaws) {
    SCOPED_TRACE(law_name(law));
    ScenarioConfig ideal;
    ideal.stiffness_nm_per_rad = kStiffness;
    const ScenarioResult truth = run_scenario(law, ideal);
    const ScenarioResult measured = run_scenario(law, measured_config());
    ASSERT_FALSE(measured.diverged);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(measured.mse[j], 2.0 * truth.mse[j] + resolution2)
          << "joint " << j + 1 << ": measured " << measured.mse[j] << " ideal " << truth.mse[j];
      std::printf("[ figure ] %s K=%.0f joint %d: mse ideal %.3e, measured %.3e (x%.2f)\n", law_name(law), kStiffness, j + 1,
                  truth.mse[j], measured.mse[j], measured.mse[j] / truth.mse[j]);
    }
  }
}

}  // namespace
}  // namespace motion::control
