#pragma once

#include <cstdint>
#include <random>

#include "control/flexible/elastic_arm.hpp"

namespace motion::control {

/// What a real elastic-joint arm measures (the study's Table 4 lists what each law needs):
/// encoders on the motor and on the link, each quantised after additive Gaussian noise, and a
/// joint torque sensor per joint. Noise is seeded: same seed, same run.
struct SensorSpec {
  double motor_counts_per_rev = 524288.0;  ///< 19-bit motor encoder
  double link_counts_per_rev = 262144.0;   ///< 18-bit output-side encoder
  double encoder_noise_counts = 1.0;       ///< σ of the noise before quantisation (counts)
  double torque_resolution_nm = 0.01;      ///< torque sensor LSB (N m)
  double torque_noise_nm = 0.05;           ///< σ of the torque sensor (N m)
  std::uint64_t seed = 1;
};

/// Which sensors a law is given.
enum SensorSet : std::uint32_t {
  kMotorEncoder = 1u << 0,
  kLinkEncoder = 1u << 1,
  kTorqueSensor = 1u << 2,
};

struct SensorReadings {
  Vec2 motor = Vec2::Zero();   ///< rad
  Vec2 link = Vec2::Zero();    ///< rad
  Vec2 torque = Vec2::Zero();  ///< N m, τ_el = K(θ − q)
};

/// Samples the true state into readings. RT-safe (std::normal_distribution does not allocate).
class SensorModel {
 public:
  explicit SensorModel(const SensorSpec& spec) noexcept : spec_(spec), rng_(spec.seed) {}
  SensorReadings sample(const Vec2& theta, const Vec2& q, const Vec2& tau_el) noexcept;
  const SensorSpec& spec() const noexcept { return spec_; }

 private:
  double encoder(double x, double counts_per_rev) noexcept;
  SensorSpec spec_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace motion::control
