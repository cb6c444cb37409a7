#include "control/models/gravity.hpp"

#include "control/models/kinematics.hpp"

namespace motion::control {

void gravity_torque(const ChainModel& model, ChainData& data, const JointVector& q, JointVector& g) noexcept {
  const Eigen::Index n = model.dof();
  joint_transforms(model, q, data);
  g.resize(n);
  Vec3 a = -model.gravity();
  for (Eigen::Index i = 0; i < n; ++i) {
    a = data.parent_r[i].transpose() * a;
    data.force[i] = model.mass(i) * a;
    data.moment[i] = model.first_moment(i).cross(a);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const Vec3& z = model.axis(i);
    g[i] = model.type(i) == JointType::kRevolute ? z.dot(data.moment[i]) : z.dot(data.force[i]);
    if (i > 0) {
      const Vec3 f = data.parent_r[i] * data.force[i];
      data.force[i - 1] += f;
      data.moment[i - 1] += data.parent_r[i] * data.moment[i] + data.parent_p[i].cross(f);
    }
  }
}

double potential_energy(const ChainModel& model, ChainData& data, const JointVector& q) noexcept {
  forward_kinematics(model, q, data);
  double u = 0.0;
  for (Eigen::Index i = 0; i < model.dof(); ++i) {
    const Vec3 c = data.world_p[i] + data.world_r[i] * model.com(i);
    u -= model.mass(i) * model.gravity().dot(c);
  }
  return u;
}

}  // namespace motion::control
