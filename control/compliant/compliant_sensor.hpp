#pragma once

#include <cstdint>
#include <random>

#include "control/models/spatial.hpp"

namespace motion::control {

/// What the compliant sensor reports: the displacement s_a of the tool centre point from the
/// virtual TCP (translation, then the rotation vector), in the distance convention — pressing
/// the tool in +z makes s_a,z negative — with its own noise and resolution, minus the offset
/// it was tared to.
struct CompliantSensorParams {
  double resolution_m = 1e-6;      ///< quantum of each translation, > 0
  double resolution_rad = 1e-5;    ///< quantum of each rotation, > 0
  double noise_m = 1e-6;           ///< Gaussian noise σ per translation, ≥ 0
  double noise_rad = 1e-5;         ///< Gaussian noise σ per rotation, ≥ 0
  std::uint64_t seed = 1;
};

class CompliantSensor {
 public:
  /// Throws std::invalid_argument naming the first invalid parameter.
  explicit CompliantSensor(const CompliantSensorParams& params);

  /// One reading of the true displacement `s_true` (base axes): noise, quantisation, minus the
  /// tare. RT-safe (the generator and distribution do not allocate).
  Vec6 read(const Vec6& s_true) noexcept;
  /// Sets the offset subtracted from every reading (e.g. the mean displacement at rest in free
  /// space, where the tool's weight is all the sensor carries). RT-safe.
  void tare(const Vec6& offset) noexcept { tare_ = offset; }
  const Vec6& tare_offset() const noexcept { return tare_; }
  /// Restarts the noise sequence. RT-safe.
  void reseed(std::uint64_t seed) noexcept { rng_.seed(seed); }

 private:
  CompliantSensorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec6 tare_ = Vec6::Zero();
};

}  // namespace motion::control
