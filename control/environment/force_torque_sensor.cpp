#include "control/environment/force_torque_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motion::control {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("force/torque sensor: ") + what);
}

bool non_negative(const Vec3& v) { return v.allFinite() && (v.array() >= 0.0).all(); }

}  // namespace

ForceTorqueSensor::ForceTorqueSensor(const ForceTorqueSensorParams& params, double sample_period_s)
    : params_(params), alpha_(0.0), rng_(params.seed) {
  require(std::isfinite(sample_period_s) && sample_period_s > 0.0, "the sample period must be > 0");
  require(non_negative(params.force_noise_n) && non_negative(params.torque_noise_nm), "noise sigmas must be >= 0");
  require(params.force_bias_n.allFinite() && params.torque_bias_nm.allFinite(), "biases must be finite");
  require(std::isfinite(params.force_range_n) && params.force_range_n > 0.0, "force_range_n must be > 0");
  require(std::isfinite(params.torque_range_nm) && params.torque_range_nm > 0.0, "torque_range_nm must be > 0");
  require(std::isfinite(params.cutoff_hz) && params.cutoff_hz > 0.0 && params.cutoff_hz < 0.5 / sample_period_s,
          "cutoff_hz must be > 0 and below the Nyquist frequency of the sample period");
  alpha_ = 1.0 - std::exp(-2.0 * std::numbers::pi * params.cutoff_hz * sample_period_s);
}

void ForceTorqueSensor::reset(const Wrench& true_wrench) noexcept {
  filtered_.force_n = true_wrench.force_n + params_.force_bias_n;
  filtered_.torque_nm = true_wrench.torque_nm + params_.torque_bias_nm;
  tare_ = Wrench{};
  tare_left_ = 0;
  reading_.wrench = filtered_;
  reading_.saturated = false;
}

const ForceTorqueReading& ForceTorqueSensor::sample(const Wrench& true_wrench) noexcept {
  bool clipped = false;
  const auto gauge = [&](double truth, double bias, double sigma, double range) {
    // Draw even when σ = 0 so the sequence of one component never depends on another's σ.
    const double raw = truth + bias + sigma * unit_(rng_);
    const double c = std::clamp(raw, -range, range);
    clipped = clipped || c != raw;
    return c;
  };
  for (int i = 0; i < 3; ++i) {
    const double f = gauge(true_wrench.force_n[i], params_.force_bias_n[i], params_.force_noise_n[i], params_.force_range_n);
    filtered_.force_n[i] += alpha_ * (f - filtered_.force_n[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const double t =
        gauge(true_wrench.torque_nm[i], params_.torque_bias_nm[i], params_.torque_noise_nm[i], params_.torque_range_nm);
    filtered_.torque_nm[i] += alpha_ * (t - filtered_.torque_nm[i]);
  }
  if (tare_left_ > 0) {
    tare_sum_.force_n += filtered_.force_n;
    tare_sum_.torque_nm += filtered_.torque_nm;
    if (--tare_left_ == 0) {
      tare_.force_n = tare_sum_.force_n / static_cast<double>(tare_count_);
      tare_.torque_nm = tare_sum_.torque_nm / static_cast<double>(tare_count_);
    }
  }
  reading_.wrench.force_n = filtered_.force_n - tare_.force_n;
  reading_.wrench.torque_nm = filtered_.torque_nm - tare_.torque_nm;
  reading_.saturated = clipped;
  return reading_;
}

void ForceTorqueSensor::tare(std::uint32_t samples) noexcept {
  if (samples <= 1) {
    tare_ = filtered_;
    reading_.wrench = Wrench{};
    tare_left_ = 0;
    return;
  }
  tare_sum_ = Wrench{};
  tare_left_ = tare_count_ = samples;
}

}  // namespace motion::control
