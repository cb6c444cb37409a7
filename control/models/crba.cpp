#include "control/models/crba.hpp"

#include "control/models/kinematics.hpp"

namespace motion::control {

void crba(const ChainModel& model, ChainData& data, const JointVector& q, JointMatrix& m) noexcept {
  const Eigen::Index n = model.dof();
  joint_transforms(model, q, data);
  m.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    data.comp_mass[i] = model.mass(i);
    data.comp_h[i] = model.first_moment(i);
    data.comp_i[i] = model.inertia_origin(i);
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    // Body j's composite is complete: its momentum under a unit rate of joint j.
    const Vec3& z = model.axis(j);
    Vec3 f, mo;
    if (model.type(j) == JointType::kRevolute) {
      f = z.cross(data.comp_h[j]);
      mo = data.comp_i[j] * z;
      m(j, j) = z.dot(mo) + model.armature(j);
    } else {
      f = data.comp_mass[j] * z;
      mo = data.comp_h[j].cross(z);
      m(j, j) = z.dot(f) + model.armature(j);
    }
    for (Eigen::Index i = j; i > 0; --i) {
      const Vec3 fp = data.parent_r[i] * f;
      mo = data.parent_r[i] * mo + data.parent_p[i].cross(fp);
      f = fp;
      const Vec3& zi = model.axis(i - 1);
      const double mij = model.type(i - 1) == JointType::kRevolute ? zi.dot(mo) : zi.dot(f);
      m(i - 1, j) = mij;
      m(j, i - 1) = mij;
    }
    if (j > 0) {
      // Shift composite j into frame j−1 and add it: I_O' = R I_O Rᵀ − m([u+p]×² − [u]×²), u = R c.
      const Mat3& r = data.parent_r[j];
      const Vec3& p = data.parent_p[j];
      const double mc = data.comp_mass[j];
      const Vec3 hr = r * data.comp_h[j];
      Mat3 shifted = r * data.comp_i[j] * r.transpose();
      shifted -= hr * p.transpose() + p * hr.transpose() + mc * (p * p.transpose());
      shifted.diagonal().array() += 2.0 * hr.dot(p) + mc * p.squaredNorm();
      data.comp_i[j - 1] += shifted;
      data.comp_h[j - 1] += hr + mc * p;
      data.comp_mass[j - 1] += mc;
    }
  }
}

}  // namespace motion::control
