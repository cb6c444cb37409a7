#include "control/compliant/compliant_sensor.hpp"

#include <cmath>
#include <stdexcept>

namespace motion::control {

CompliantSensor::CompliantSensor(const CompliantSensorParams& params) : params_(params), rng_(params.seed) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("compliant sensor: ") + what);
  };
  require(std::isfinite(params.resolution_m) && params.resolution_m > 0.0, "resolution_m must be > 0");
  require(std::isfinite(params.resolution_rad) && params.resolution_rad > 0.0, "resolution_rad must be > 0");
  require(std::isfinite(params.noise_m) && params.noise_m >= 0.0, "noise_m must be >= 0");
  require(std::isfinite(params.noise_rad) && params.noise_rad >= 0.0, "noise_rad must be >= 0");
}

Vec6 CompliantSensor::read(const Vec6& s_true) noexcept {
  Vec6 s;
  for (int i = 0; i < 6; ++i) {
    const bool linear = i < 3;
    const double sigma = linear ? params_.noise_m : params_.noise_rad;
    const double quantum = linear ? params_.resolution_m : params_.resolution_rad;
    const double noisy = s_true[i] + (sigma > 0.0 ? sigma * normal_(rng_) : 0.0);
    s[i] = quantum * std::round(noisy / quantum) - tare_[i];
  }
  return s;
}

}  // namespace motion::control
