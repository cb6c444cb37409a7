#include "drivers/cia402/scaling.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace motion::drivers::cia402 {
namespace {

template <typename Int>
Int saturate_round(double v) noexcept {
  if (std::isnan(v)) return 0;
  const double r = std::round(v);
  if (r >= static_cast<double>(std::numeric_limits<Int>::max())) return std::numeric_limits<Int>::max();
  if (r <= static_cast<double>(std::numeric_limits<Int>::min())) return std::numeric_limits<Int>::min();
  return static_cast<Int>(r);
}

double rad_per_count(const AxisScaling& s) noexcept {
  return 2.0 * std::numbers::pi / (s.counts_per_rev * s.gear_ratio);
}

}  // namespace

void AxisScaling::validate() const {
  if (!(std::isfinite(counts_per_rev) && counts_per_rev > 0.0)) {
    throw std::invalid_argument("cia402 scaling: counts_per_rev must be finite and > 0");
  }
  if (!(std::isfinite(gear_ratio) && gear_ratio > 0.0)) {
    throw std::invalid_argument("cia402 scaling: gear_ratio must be finite and > 0");
  }
  if (rated_torque_mnm == 0) {
    throw std::invalid_argument("cia402 scaling: rated torque (6076h) must be > 0 mN m");
  }
}

double AxisScaling::counts_to_rad(std::int32_t counts) const noexcept {
  return static_cast<double>(counts) * rad_per_count(*this);
}

std::int32_t AxisScaling::rad_to_counts(double rad) const noexcept {
  return saturate_round<std::int32_t>(rad / rad_per_count(*this));
}

double AxisScaling::counts_s_to_rad_s(std::int32_t counts_s) const noexcept {
  return static_cast<double>(counts_s) * rad_per_count(*this);
}

std::int32_t AxisScaling::rad_s_to_counts_s(double rad_s) const noexcept {
  return saturate_round<std::int32_t>(rad_s / rad_per_count(*this));
}

double AxisScaling::nm_per_permille() const noexcept {
  // per-mille of the motor's rated torque (mN m), seen at the joint through the gear
  return static_cast<double>(rated_torque_mnm) * 1e-6 * gear_ratio;
}

double AxisScaling::permille_to_nm(std::int16_t permille) const noexcept {
  return static_cast<double>(permille) * nm_per_permille();
}

std::int16_t AxisScaling::nm_to_permille(double nm) const noexcept {
  return saturate_round<std::int16_t>(nm / nm_per_permille());
}

}  // namespace motion::drivers::cia402
