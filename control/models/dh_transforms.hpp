#pragma once

#include <cmath>

#include <Eigen/Geometry>

#include "control/models/chain_data.hpp"

namespace motion::control {

/// The joint transforms at q in DH form, in one pass: cos θ, sin θ and the origin of every
/// joint's frame in its parent's (data.cos_theta, data.sin_theta, data.origin_m). The only transcendental work of a
/// dynamics call; CRBA and RNEA both read it. RT-safe.
template <int N>
inline void dh_joint_transforms(const DhChain& chain, const JointVector& q, ChainData& data) noexcept {
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) {
    const DhJoint& j = chain.joint[i];
    data.origin_m[i] = j.origin_m;
    if (j.revolute) {
      const double theta = j.theta0_rad + q[i];
      data.cos_theta[i] = std::cos(theta);
      data.sin_theta[i] = std::sin(theta);
    } else {
      data.cos_theta[i] = j.cos_theta0;
      data.sin_theta[i] = j.sin_theta0;
      data.origin_m[i] += q[i] * j.slide_axis;
    }
  }
}

// The two plane rotations of a joint, Rx(α) and Rz(θ), and their transposes: 4 products each.
inline V3 rot_x(const DhJoint& j, const V3& v) noexcept {
  return {v.x, j.cos_alpha * v.y - j.sin_alpha * v.z, j.sin_alpha * v.y + j.cos_alpha * v.z};
}
inline V3 rot_x_t(const DhJoint& j, const V3& v) noexcept {
  return {v.x, j.cos_alpha * v.y + j.sin_alpha * v.z, j.cos_alpha * v.z - j.sin_alpha * v.y};
}
inline V3 rot_z(double c, double s, const V3& v) noexcept { return {c * v.x - s * v.y, s * v.x + c * v.y, v.z}; }
inline V3 rot_z_t(double c, double s, const V3& v) noexcept { return {c * v.x + s * v.y, c * v.y - s * v.x, v.z}; }

}  // namespace motion::control
