#include "control/models/kinematics.hpp"

#include <cmath>

namespace motion::control {

void joint_transforms(const ChainModel& model, const JointVector& q, ChainData& data) noexcept {
  const Eigen::Index n = model.dof();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat3& r0 = model.origin_rotation(i);
    if (model.type(i) == JointType::kRevolute) {
      const double s = std::sin(q[i]);
      const double c = std::cos(q[i]);
      Mat3& r = data.parent_r[i];
      // R0 · R_axis(q) column by column for coordinate axes (the usual URDF case).
      switch (model.axis_kind(i)) {
        case AxisKind::kX:
          r.col(0) = r0.col(0);
          r.col(1) = c * r0.col(1) + s * r0.col(2);
          r.col(2) = c * r0.col(2) - s * r0.col(1);
          break;
        case AxisKind::kY:
          r.col(0) = c * r0.col(0) - s * r0.col(2);
          r.col(1) = r0.col(1);
          r.col(2) = s * r0.col(0) + c * r0.col(2);
          break;
        case AxisKind::kZ:
          r.col(0) = c * r0.col(0) + s * r0.col(1);
          r.col(1) = c * r0.col(1) - s * r0.col(0);
          r.col(2) = r0.col(2);
          break;
        case AxisKind::kGeneral:
          r.noalias() = r0 * axis_rotation(model.axis(i), s, c);
          break;
      }
      data.parent_p[i] = model.origin_translation(i);
    } else {
      data.parent_r[i] = r0;
      data.parent_p[i].noalias() = model.origin_translation(i) + r0 * (model.axis(i) * q[i]);
    }
  }
}

void forward_kinematics(const ChainModel& model, const JointVector& q, ChainData& data) noexcept {
  joint_transforms(model, q, data);
  data.world_r[0] = data.parent_r[0];
  data.world_p[0] = data.parent_p[0];
  for (Eigen::Index i = 1; i < model.dof(); ++i) {
    data.world_r[i].noalias() = data.world_r[i - 1] * data.parent_r[i];
    data.world_p[i].noalias() = data.world_p[i - 1] + data.world_r[i - 1] * data.parent_p[i];
  }
}

Eigen::Isometry3d tip_pose(const ChainModel& model, const ChainData& data, const Eigen::Isometry3d& tool) noexcept {
  const Eigen::Index last = model.dof() - 1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = data.world_r[last];
  pose.translation() = data.world_p[last];
  return pose * tool;
}

void jacobian(const ChainModel& model, const ChainData& data, const Vec3& tool_point_m,
              Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>& j) noexcept {
  const Eigen::Index n = model.dof();
  j.resize(6, n);
  const Vec3 tip = data.world_p[n - 1] + data.world_r[n - 1] * tool_point_m;
  for (Eigen::Index i = 0; i < n; ++i) {
    // The joint axis is fixed in the child frame, so child and joint axes coincide.
    const Vec3 z = data.world_r[i] * model.axis(i);
    if (model.type(i) == JointType::kRevolute) {
      j.col(i).head<3>() = z.cross(tip - data.world_p[i]);
      j.col(i).tail<3>() = z;
    } else {
      j.col(i).head<3>() = z;
      j.col(i).tail<3>().setZero();
    }
  }
}

}  // namespace motion::control
