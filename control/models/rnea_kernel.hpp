#pragma once

#include "control/models/dh_transforms.hpp"

namespace motion::control {

/// RNEA for a chain of exactly N joints in DH frames, after dh_joint_transforms<N>. Each link's
/// velocity and acceleration reach its frame by two plane rotations; the acceleration tensor
/// W = [ω̇]× + [ω]×² of the link serves twice, for its own Newton equation (W h, h = m c) and
/// for the acceleration of the next joint's origin (a + W p); the Euler equation is taken about
/// the link origin, so nothing shifts to the centre of mass. The backward pass carries the
/// summed wrench down by the same rotations. kWithAcceleration = false drops q̈ (the bias
/// C q̇ + g of forward dynamics) without reading it. Writes tau[0..N). RT-safe.
template <int N, bool kWithAcceleration, typename Out>
inline void dh_rnea(const DhChain& chain, const ChainData& data, const JointVector& qd, const JointVector& qdd,
                    bool with_gravity, Out& tau) noexcept {
  V3 force[N], moment[N];
  // The base frame is joint 0's at q = 0 and does not move: link 0 starts from rest, with the
  // base acceleration −g.
  V3 w{0.0, 0.0, 0.0}, wd{0.0, 0.0, 0.0}, a{0.0, 0.0, 0.0};
  if (with_gravity) a = rot_z_t(data.cos_theta[0], data.sin_theta[0], -v3(chain.gravity_m_s2));
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) {
    const DhJoint& j = chain.joint[i];
    if (i > 0) {  // the parent's motion, at this joint's origin already, into this frame
      const double c = data.cos_theta[i], s = data.sin_theta[i];
      w = rot_z_t(c, s, rot_x_t(j, w));
      wd = rot_z_t(c, s, rot_x_t(j, wd));
      a = rot_z_t(c, s, rot_x_t(j, a));
    }
    const double rate = qd[i];
    const double acc = kWithAcceleration ? qdd[i] : 0.0;
    if (j.revolute) {  // ω̇ += ω × ż q̇ + ż q̈, ω += ż q̇ with ż = (0, 0, 1)
      wd.x += w.y * rate;
      wd.y -= w.x * rate;
      wd.z += acc;
      w.z += rate;
    } else {  // a += 2 ω × ż q̇ + ż q̈
      a.x += 2.0 * w.y * rate;
      a.y -= 2.0 * w.x * rate;
      a.z += acc;
    }
    const Mat33 acc_tensor = acceleration_tensor(w, wd);
    const V3 h = v3(j.first_moment);
    const V3 iw = j.inertia * w;
    force[i] = j.mass_kg * a + acc_tensor * h;
    moment[i] = j.inertia * wd + cross(w, iw) + cross(h, a);
    if (i + 1 < N) a += acc_tensor * v3(data.origin_m[i + 1]);
  }
  V3 f = force[N - 1], n = moment[N - 1];
#pragma GCC unroll 8
  for (int i = N - 1; i >= 0; --i) {
    const DhJoint& j = chain.joint[i];
    tau[i] = j.revolute ? n.z : f.z;
    if constexpr (kWithAcceleration) tau[i] += j.armature_kgm2 * qdd[i];
    if (i == 0) break;
    // The wrench on link i, about its origin, as the parent feels it.
    const double c = data.cos_theta[i], s = data.sin_theta[i];
    const V3 fp = rot_x(j, rot_z(c, s, f));
    n = rot_x(j, rot_z(c, s, n)) + cross(v3(data.origin_m[i]), fp) + moment[i - 1];
    f = fp + force[i - 1];
  }
}

}  // namespace motion::control
