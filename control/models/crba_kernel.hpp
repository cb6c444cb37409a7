#pragma once

#include "control/models/dh_transforms.hpp"

namespace motion::control {

/// CRBA for a chain of exactly N joints in DH frames, after dh_joint_transforms<N>. Column j
/// is the momentum that a unit rate of joint j gives composite body j (read straight off its
/// inertia, the axis being z), carried down the chain by two plane rotations and one cross
/// product per joint; each M(i, j) is then one component. Composites move to the parent by the
/// double-angle turns and the parallel-axis shift of Sym3. Writes m(0..N, 0..N), symmetric. RT-safe.
template <int N, typename Matrix>
inline void dh_crba(const DhChain& chain, const ChainData& data, Matrix& m) noexcept {
  double mass[N];
  V3 h[N];
  Sym3 inertia[N];
  for (int k = 0; k < N; ++k) {
    mass[k] = chain.joint[k].mass_kg;
    h[k] = v3(chain.joint[k].first_moment);
    inertia[k] = chain.joint[k].inertia;
  }
#pragma GCC unroll 8
  for (int col = N - 1; col >= 0; --col) {
    const DhJoint& jc = chain.joint[col];
    const Sym3& ic = inertia[col];
    V3 f, mo;
    if (jc.revolute) {
      f = {-h[col].y, h[col].x, 0.0};  // ż × h
      mo = {ic.xz, ic.yz, ic.zz};       // I ż
      m(col, col) = ic.zz + jc.armature_kgm2;
    } else {
      f = {0.0, 0.0, mass[col]};         // m ż
      mo = {h[col].y, -h[col].x, 0.0};  // h × ż
      m(col, col) = mass[col] + jc.armature_kgm2;
    }
#pragma GCC unroll 8
    for (int i = col; i > 0; --i) {
      const DhJoint& j = chain.joint[i];
      const double c = data.cos_theta[i], s = data.sin_theta[i];
      f = rot_x(j, rot_z(c, s, f));
      mo = rot_x(j, rot_z(c, s, mo)) + cross(v3(data.origin_m[i]), f);
      const double mij = chain.joint[i - 1].revolute ? mo.z : f.z;
      m(i - 1, col) = mij;
      m(col, i - 1) = mij;
    }
    if (col == 0) break;
    // Composite col, complete now, joins its parent's: turned into the parent's axes, then
    // moved to its origin.
    const double c = data.cos_theta[col], s = data.sin_theta[col];
    const V3 p = v3(data.origin_m[col]);
    const V3 hp = rot_x(jc, rot_z(c, s, h[col]));
    const Sym3 turned =
        turned_about_x(turned_about_z(ic, c, s), jc.cos_alpha, jc.sin_alpha, jc.cos_2alpha, jc.sin_2alpha);
    inertia[col - 1] += shifted_inertia(turned, mass[col], hp, p);
    h[col - 1] += hp + mass[col] * p;
    mass[col - 1] += mass[col];
  }
}

}  // namespace motion::control
