#pragma once

#include <cstdint>

namespace motion::drivers::cia402 {

/// Conversion between a drive's integer units and SI units at the joint.
/// Position 6064h/607Ah in encoder counts, velocity 606Ch/60FFh in counts/s, torque
/// 6077h/6071h in per-mille of the rated torque 6076h (mN m, motor side). `gear_ratio` is motor
/// revolutions per joint revolution: joint angle = motor angle / gear, joint torque = motor
/// torque · gear. All conversions are RT-safe; out-of-range values saturate to the integer range
/// (a saturated target is never silently wrapped).
struct AxisScaling {
  double counts_per_rev = 131072.0;
  double gear_ratio = 1.0;
  std::uint32_t rated_torque_mnm = 1000;  ///< 6076h

  /// Throws std::invalid_argument unless every field is finite and positive. Non-RT.
  void validate() const;

  double counts_to_rad(std::int32_t counts) const noexcept;
  std::int32_t rad_to_counts(double rad) const noexcept;
  double counts_s_to_rad_s(std::int32_t counts_s) const noexcept;
  std::int32_t rad_s_to_counts_s(double rad_s) const noexcept;
  double permille_to_nm(std::int16_t permille) const noexcept;
  std::int16_t nm_to_permille(double nm) const noexcept;
  /// Joint torque of one per-mille step (the torque resolution). RT-safe.
  double nm_per_permille() const noexcept;
};

}  // namespace motion::drivers::cia402
