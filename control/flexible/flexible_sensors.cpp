#include "control/flexible/flexible_sensors.hpp"

#include <cmath>
#include <numbers>

namespace motion::control {

double SensorModel::encoder(double x, double counts_per_rev) noexcept {
  const double counts = x * counts_per_rev / (2.0 * std::numbers::pi) + spec_.encoder_noise_counts * normal_(rng_);
  return std::floor(counts) * 2.0 * std::numbers::pi / counts_per_rev;
}

SensorReadings SensorModel::sample(const Vec2& theta, const Vec2& q, const Vec2& tau_el) noexcept {
  SensorReadings r;
  for (int i = 0; i < 2; ++i) {
    r.motor[i] = encoder(theta[i], spec_.motor_counts_per_rev);
    r.link[i] = encoder(q[i], spec_.link_counts_per_rev);
    const double t = tau_el[i] + spec_.torque_noise_nm * normal_(rng_);
    r.torque[i] = std::round(t / spec_.torque_resolution_nm) * spec_.torque_resolution_nm;
  }
  return r;
}

}  // namespace motion::control
