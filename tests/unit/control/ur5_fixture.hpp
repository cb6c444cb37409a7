#pragma once

#include <Eigen/Geometry>

#include "control/kinematics/serial_kinematics.hpp"
#include "control/models/chain_model.hpp"

namespace motion::control::test {

/// The UR5-like arm of config/robots (YAML: the law's file; URDF: the plant's).
ChainModel ur5_yaml();
ChainModel ur5_urdf();
/// The same arm with the reflected rotor inertia of ~100:1 gears on its joints (0.4 kg m² on
/// the three big joints, 0.1 kg m² on the wrist), which this model otherwise leaves out.
ChainModel with_rotors(const ChainModel& arm);
/// The UR5's tool flange (tool0) in its last link's frame, as ur5.urdf places it.
Eigen::Isometry3d ur5_flange();
/// A probe `length_m` long along the flange's z: the tool frame in the last link's frame.
Eigen::Isometry3d ur5_tool(double length_m = 0.1);
/// Kinematics of that tool with the URDF's joint limits (±2π, elbow ±π).
SerialKinematicsConfig ur5_kinematics_config(Eigen::Index task_dim = 6);
/// A working pose with the tool pointing straight down in front of the base.
JointVector ur5_down_pose();

}  // namespace motion::control::test
