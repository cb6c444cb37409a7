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

/// A 3-vector as three doubles: the kernels' working type. Plain scalars keep their products in
/// registers, where Eigen's 3-vectors mix two-wide packets with a scalar tail and shuffle. RT-safe.
struct V3 {
  double x, y, z;
};
inline V3 v3(const Vec3& v) noexcept { return {v.x(), v.y(), v.z()}; }
inline V3 operator+(const V3& a, const V3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3& operator+=(V3& a, const V3& b) noexcept {
  a = a + b;
  return a;
}
inline V3 operator-(const V3& a) noexcept { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(double k, const V3& a) noexcept { return {k * a.x, k * a.y, k * a.z}; }
inline double dot(const V3& a, const V3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// A general 3×3 matrix by rows, for products that stay in registers. RT-safe.
struct Mat33 {
  V3 r0, r1, r2;
  V3 operator*(const V3& v) const noexcept { return {dot(r0, v), dot(r1, v), dot(r2, v)}; }
};

/// The acceleration tensor W = [ω̇]× + [ω]×² of a body turning at ω and accelerating at ω̇:
/// W r = ω̇ × r + ω × (ω × r), the acceleration of the point at r relative to the origin's.
/// [ω]×² = ω ωᵀ − |ω|² 1, so it costs six products. RT-safe.
inline Mat33 acceleration_tensor(const V3& w, const V3& wd) noexcept {
  const double xx = w.x * w.x, yy = w.y * w.y, zz = w.z * w.z;
  const double xy = w.x * w.y, xz = w.x * w.z, yz = w.y * w.z;
  return {{-(yy + zz), xy - wd.z, xz + wd.y}, {xy + wd.z, -(xx + zz), yz - wd.x}, {xz - wd.y, yz + wd.x, -(xx + yy)}};
}

/// A symmetric 3×3 matrix (an inertia tensor) by its six distinct entries, so that turning and
/// shifting it touch each entry once. RT-safe.
struct Sym3 {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;

  static Sym3 from(const Mat3& m) noexcept { return {m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2)}; }
  Mat3 matrix() const noexcept {
    Mat3 m;
    m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return m;
  }
  V3 operator*(const V3& v) const noexcept {
    return {xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z, xz * v.x + yz * v.y + zz * v.z};
  }
  Sym3& operator+=(const Sym3& o) noexcept {
    xx += o.xx;
    yy += o.yy;
    zz += o.zz;
    xy += o.xy;
    xz += o.xz;
    yz += o.yz;
    return *this;
  }
};

/// Rz(θ) S Rz(θ)ᵀ from cos θ and sin θ (the double-angle form: one product per entry). RT-safe.
inline Sym3 turned_about_z(const Sym3& s, double c, double sn) noexcept {
  const double c2 = c * c - sn * sn, s2 = 2.0 * c * sn;
  const double mean = 0.5 * (s.xx + s.yy), half_diff = 0.5 * (s.xx - s.yy);
  return {mean + c2 * half_diff - s2 * s.xy, mean - c2 * half_diff + s2 * s.xy, s.zz,
          s2 * half_diff + c2 * s.xy,      c * s.xz - sn * s.yz,             sn * s.xz + c * s.yz};
}

/// Rx(α) S Rx(α)ᵀ from cos α, sin α, cos 2α and sin 2α (constants of a joint). RT-safe.
inline Sym3 turned_about_x(const Sym3& s, double c, double sn, double c2, double s2) noexcept {
  const double mean = 0.5 * (s.yy + s.zz), half_diff = 0.5 * (s.yy - s.zz);
  return {s.xx, mean + c2 * half_diff - s2 * s.yz, mean - c2 * half_diff + s2 * s.yz,
          c * s.xy - sn * s.xz, sn * s.xy + c * s.xz, s2 * half_diff + c2 * s.yz};
}

/// The rotational inertia of a body (mass m, first moment h and inertia S about the current
/// origin) about a new origin from which the current one lies at p, axes unchanged: the
/// parallel-axis theorem in the form S − (p uᵀ + u pᵀ) + 2 (p·u) 1 with u = h + m p / 2. RT-safe.
inline Sym3 shifted_inertia(const Sym3& s, double m, const V3& h, const V3& p) noexcept {
  const V3 u = h + (0.5 * m) * p;
  const double diag = 2.0 * dot(p, u);
  return {s.xx - 2.0 * p.x * u.x + diag, s.yy - 2.0 * p.y * u.y + diag, s.zz - 2.0 * p.z * u.z + diag,
          s.xy - p.x * u.y - u.x * p.y,  s.xz - p.x * u.z - u.x * p.z,  s.yz - p.y * u.z - u.y * p.z};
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
