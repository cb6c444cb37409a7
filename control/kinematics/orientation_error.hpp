#pragma once

#include <cmath>

#include <Eigen/Geometry>

#include "control/models/spatial.hpp"

namespace motion::control {

/// The rotation vector θ·u of a rotation matrix (the logarithm map, θ ∈ [0, π]), through the
/// unit quaternion so that it stays accurate near θ = 0 and θ = π. RT-safe, allocation-free.
inline Vec3 rotation_vector(const Mat3& r) noexcept {
  Eigen::Quaterniond q(r);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the shorter way round
  const double s = q.vec().norm();
  // Below s ≈ 1e-8 the series θ/s = 2 + O(s²) is exact in double precision.
  if (s < 1e-8) return 2.0 * q.vec();
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

/// Orientation error of `actual` from `desired`, both in the base frame: the rotation vector of
/// actual·desiredᵀ, i.e. the base-frame rotation that carries the desired frame onto the actual
/// one. Its time derivative satisfies θ·θ̇ = θ·(ω − ω_d) exactly, so ½ K |θ|² is an exact
/// rotational spring energy. RT-safe.
inline Vec3 orientation_error(const Mat3& actual, const Mat3& desired) noexcept {
  return rotation_vector(actual * desired.transpose());
}

}  // namespace motion::control
