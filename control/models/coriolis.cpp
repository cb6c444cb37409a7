#include "control/models/coriolis.hpp"

#include "control/models/kinematics.hpp"

namespace motion::control {

void coriolis_matrix(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
                     JointMatrix& c) noexcept {
  const Eigen::Index n = model.dof();
  forward_kinematics(model, q, data);
  c.resize(n, n);

  Vec6 v_prev = Vec6::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat3& r = data.world_r[i];
    const Vec3& p = data.world_p[i];
    const Vec3 z = r * model.axis(i);
    Vec6& s = data.s[i];
    if (model.type(i) == JointType::kRevolute) {
      s << z, p.cross(z);
    } else {
      s << Vec3::Zero(), z;
    }
    data.v[i] = v_prev + s * qd[i];
    data.s_dot[i] = motion_cross(data.v[i]) * s;
    v_prev = data.v[i];

    // Spatial inertia at the base origin in base axes.
    const double mass = model.mass(i);
    const Vec3 com = p + r * model.com(i);
    const Mat3 cx = skew(com);
    Mat6& inertia = data.body_i[i];
    inertia.topLeftCorner<3, 3>() = r * model.inertia_com(i) * r.transpose() - mass * (cx * cx);
    inertia.topRightCorner<3, 3>() = mass * cx;
    inertia.bottomLeftCorner<3, 3>() = -mass * cx;
    inertia.bottomRightCorner<3, 3>() = mass * Mat3::Identity();
  }

  data.comp_inertia.setZero();
  data.comp_b.setZero();
  for (Eigen::Index m = n - 1; m >= 0; --m) {
    const Mat6& inertia = data.body_i[m];
    const Vec6& vm = data.v[m];
    data.comp_inertia += inertia;
    data.comp_b += 0.5 * (force_cross(vm) * inertia + force_cross_bar(inertia * vm) - inertia * motion_cross(vm));

    const Vec6& sm = data.s[m];
    const Vec6 col = data.comp_inertia * data.s_dot[m] + data.comp_b * sm;
    const Vec6 row_i = data.comp_inertia * sm;  // symmetric
    const Vec6 row_b = data.comp_b.transpose() * sm;
    for (Eigen::Index k = 0; k <= m; ++k) c(m, k) = row_i.dot(data.s_dot[k]) + row_b.dot(data.s[k]);
    for (Eigen::Index j = 0; j < m; ++j) c(j, m) = data.s[j].dot(col);
  }
}

}  // namespace motion::control
