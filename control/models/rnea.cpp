#include "control/models/rnea.hpp"

#include "control/models/kinematics.hpp"

namespace motion::control {

void rnea(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
          const JointVector& qdd, JointVector& tau) noexcept {
  rnea(model, data, q, qd, qdd, true, tau);
}

void rnea(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
          const JointVector& qdd, bool with_gravity, JointVector& tau) noexcept {
  const Eigen::Index n = model.dof();
  joint_transforms(model, q, data);
  tau.resize(n);

  Vec3 w_prev = Vec3::Zero();
  Vec3 wd_prev = Vec3::Zero();
  Vec3 a_prev = with_gravity ? Vec3(-model.gravity()) : Vec3(Vec3::Zero());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat3& r = data.parent_r[i];
    const Vec3& p = data.parent_p[i];
    const Vec3& z = model.axis(i);
    Vec3 w = r.transpose() * w_prev;
    Vec3 wd = r.transpose() * wd_prev;
    Vec3 a = r.transpose() * (a_prev + wd_prev.cross(p) + w_prev.cross(w_prev.cross(p)));
    if (model.type(i) == JointType::kRevolute) {
      wd += w.cross(z * qd[i]) + z * qdd[i];
      w += z * qd[i];
    } else {
      a += 2.0 * w.cross(z * qd[i]) + z * qdd[i];
    }
    const Vec3& h = model.first_moment(i);
    const Mat3& io = model.inertia_origin(i);
    // Newton–Euler about the link origin (not the centre of mass), which avoids a shift.
    data.force[i] = model.mass(i) * a + wd.cross(h) + w.cross(w.cross(h));
    data.moment[i] = io * wd + w.cross(io * w) + h.cross(a);
    w_prev = w;
    wd_prev = wd;
    a_prev = a;
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const Vec3& z = model.axis(i);
    tau[i] = (model.type(i) == JointType::kRevolute ? z.dot(data.moment[i]) : z.dot(data.force[i])) +
             model.armature(i) * qdd[i];
    if (i > 0) {
      const Vec3 f = data.parent_r[i] * data.force[i];
      data.force[i - 1] += f;
      data.moment[i - 1] += data.parent_r[i] * data.moment[i] + data.parent_p[i].cross(f);
    }
  }
}

}  // namespace motion::control
