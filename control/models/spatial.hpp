#pragma once

#include <Eigen/Core>

namespace motion::control {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// [v]×, the cross-product matrix: skew(a) b = a × b. RT-safe.
inline Mat3 skew(const Vec3& v) noexcept {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// Rotation about the unit vector `axis` by the angle whose sine and cosine are s and c
/// (Rodrigues). RT-safe.
inline Mat3 axis_rotation(const Vec3& axis, double s, double c) noexcept {
  const Mat3 k = skew(axis);
  return Mat3::Identity() + s * k + (1.0 - c) * (k * k);
}

/// URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll). Set-up code.
Mat3 rpy_rotation(const Vec3& rpy) noexcept;

// Spatial vectors are Plücker coordinates (angular; linear) at the world origin, in world axes.

/// Motion cross product v× (acts on motion vectors). RT-safe.
inline Mat6 motion_cross(const Vec6& v) noexcept {
  Mat6 x = Mat6::Zero();
  const Mat3 w = skew(v.head<3>());
  x.topLeftCorner<3, 3>() = w;
  x.bottomRightCorner<3, 3>() = w;
  x.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
  return x;
}

/// Force cross product v×* = −(v×)ᵀ (acts on force vectors). RT-safe.
inline Mat6 force_cross(const Vec6& v) noexcept {
  Mat6 x = Mat6::Zero();
  const Mat3 w = skew(v.head<3>());
  x.topLeftCorner<3, 3>() = w;
  x.bottomRightCorner<3, 3>() = w;
  x.topRightCorner<3, 3>() = skew(v.tail<3>());
  return x;
}

/// The matrix f×̄* with (f×̄*) v = v ×* f, for a force f = (n; f). RT-safe.
inline Mat6 force_cross_bar(const Vec6& f) noexcept {
  Mat6 x = Mat6::Zero();
  const Mat3 fl = skew(f.tail<3>());
  x.topLeftCorner<3, 3>() = -skew(f.head<3>());
  x.topRightCorner<3, 3>() = -fl;
  x.bottomLeftCorner<3, 3>() = -fl;
  return x;
}

}  // namespace motion::control
