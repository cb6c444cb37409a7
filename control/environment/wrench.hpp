#pragma once

#include <Eigen/Geometry>

#include "control/kinematics/kinematics.hpp"
#include "control/models/spatial.hpp"

namespace motion::control {

/// A force and a torque about a stated point, in stated axes.
struct Wrench {
  Vec3 force_n = Vec3::Zero();
  Vec3 torque_nm = Vec3::Zero();
};

/// The wrench of a force (base axes) acting at `point_m` (base frame), as seen in `frame`
/// (its pose in the base frame): axes of the frame, torque about its origin. RT-safe.
inline Wrench wrench_in_frame(const Vec3& force_n, const Vec3& point_m, const Eigen::Isometry3d& frame) noexcept {
  Wrench w;
  const Mat3 rt = frame.linear().transpose();
  w.force_n = rt * force_n;
  w.torque_nm = rt * (point_m - frame.translation()).cross(force_n);
  return w;
}

/// A wrench given in `frame` (axes, torque about its origin) expressed in base axes with the
/// torque about `point_m` (base frame). The inverse of wrench_in_frame for a force at the point.
inline Wrench wrench_in_base_about(const Wrench& in_frame, const Eigen::Isometry3d& frame, const Vec3& point_m) noexcept {
  Wrench w;
  w.force_n = frame.linear() * in_frame.force_n;
  // Moving the reference point from the frame origin o to p: τ_p = τ_o − (p − o) × f.
  w.torque_nm = frame.linear() * in_frame.torque_nm - (point_m - frame.translation()).cross(w.force_n);
  return w;
}

/// The wrench a tool-frame law takes (base axes, torque about the tool point; task_dim
/// entries: force, then torque where the task has rotations) from a force/torque sensor's
/// reading, given the tool's pose and the tool frame in the sensor's frame. RT-safe.
inline void tool_wrench_from_sensor(const Wrench& reading, const TaskPose& tool, const Eigen::Isometry3d& tool_in_sensor,
                                    Eigen::Index task_dim, TaskVector& out) noexcept {
  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();
  tool_pose.linear() = tool.rotation;
  tool_pose.translation() = tool.position_m;
  const Wrench w = wrench_in_base_about(reading, tool_pose * tool_in_sensor.inverse(), tool.position_m);
  out.resize(task_dim);
  out.head<3>() = w.force_n;
  if (task_dim == 6) out.tail<3>() = w.torque_nm;
}

}  // namespace motion::control
