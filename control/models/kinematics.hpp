#pragma once

#include <Eigen/Geometry>

#include "control/models/chain_data.hpp"

namespace motion::control {

/// Joint transforms at q: data.parent_r/parent_p (frame i in frame i−1). RT-safe.
void joint_transforms(const ChainModel& model, const JointVector& q, ChainData& data) noexcept;

/// Forward kinematics: joint_transforms plus every link frame in the base frame
/// (data.world_r/world_p). RT-safe.
void forward_kinematics(const ChainModel& model, const JointVector& q, ChainData& data) noexcept;

/// Pose of the last link's frame offset by `tool` (in that frame), in the base frame. Call
/// forward_kinematics first. RT-safe.
Eigen::Isometry3d tip_pose(const ChainModel& model, const ChainData& data,
                           const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity()) noexcept;

/// Geometric Jacobian of the point `tool_point_m` (in the last link's frame), base axes:
/// rows 0–2 linear velocity, rows 3–5 angular velocity. Call forward_kinematics first. RT-safe.
void jacobian(const ChainModel& model, const ChainData& data, const Vec3& tool_point_m,
              Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>& j) noexcept;

}  // namespace motion::control
