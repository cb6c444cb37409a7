#pragma once

#include <cstdint>
#include <random>

#include "control/environment/wrench.hpp"

namespace motion::control {

/// A simulated 6-axis force/torque sensor between flange and tool. Per sample:
///   raw = clip(true + bias + noise, ±range),  reading ← reading + α (raw − reading) − tare,
/// with white Gaussian noise (σ per component, seeded), a constant bias (what an untared
/// sensor shows), clipping at the gauge range (reported), and a first-order low-pass of cutoff
/// f_c at the sample period T (α = 1 − e^{−2π f_c T}), as a sensor's own filter does.
struct ForceTorqueSensorParams {
  Vec3 force_noise_n = Vec3::Zero();    ///< σ per force component, ≥ 0
  Vec3 torque_noise_nm = Vec3::Zero();  ///< σ per torque component, ≥ 0
  Vec3 force_bias_n = Vec3::Zero();
  Vec3 torque_bias_nm = Vec3::Zero();
  double force_range_n = 500.0;         ///< |component| clipped here, > 0
  double torque_range_nm = 50.0;        ///< > 0
  double cutoff_hz = 200.0;             ///< > 0 and below the Nyquist frequency 1/(2T)
  std::uint64_t seed = 1;
};

struct ForceTorqueReading {
  Wrench wrench;           ///< sensor axes, torque about the sensor origin
  bool saturated = false;  ///< a raw component hit its range this sample
};

class ForceTorqueSensor {
 public:
  /// Throws std::invalid_argument naming the parameter (negative σ, non-positive range,
  /// cutoff ≤ 0 or at/above Nyquist, period ≤ 0, NaN).
  ForceTorqueSensor(const ForceTorqueSensorParams& params, double sample_period_s);

  /// Starts the filter at `true_wrench` plus bias, with no tare (what a sensor shows at power-up).
  void reset(const Wrench& true_wrench) noexcept;
  /// One sample of the true wrench (sensor axes, torque about its origin). RT-safe.
  const ForceTorqueReading& sample(const Wrench& true_wrench) noexcept;
  /// Zeroes the reading (a sensor's bias/tare command): the mean of the next `samples`
  /// filtered readings becomes the zero of the later ones; until then readings stay as they
  /// were. One sample takes the filter's noise into the zero, n samples about 1/√n of it.
  /// RT-safe.
  void tare(std::uint32_t samples = 1) noexcept;
  /// True while a tare is collecting its samples.
  bool taring() const noexcept { return tare_left_ > 0; }

  const ForceTorqueReading& reading() const noexcept { return reading_; }
  const ForceTorqueSensorParams& params() const noexcept { return params_; }

 private:
  ForceTorqueSensorParams params_;
  double alpha_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  Wrench filtered_, tare_, tare_sum_;
  std::uint32_t tare_left_ = 0, tare_count_ = 0;
  ForceTorqueReading reading_;
};

}  // namespace motion::control
