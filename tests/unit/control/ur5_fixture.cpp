#include "ur5_fixture.hpp"

#include <numbers>
#include <string>
#include <vector>

#include "control/io/urdf_loader.hpp"
#include "control/io/yaml_loader.hpp"

namespace motion::control::test {

ChainModel ur5_yaml() { return load_chain_yaml(std::string(MOTION_ROBOTS_DIR) + "/ur5.yaml"); }

ChainModel ur5_urdf() { return load_urdf(std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf"); }

ChainModel with_rotors(const ChainModel& arm) {
  std::vector<ChainJointSpec> joints;
  for (Eigen::Index i = 0; i < arm.dof(); ++i) {
    ChainJointSpec j = arm.spec(i);
    j.armature_kgm2 = i < 3 ? 0.4 : 0.1;
    joints.push_back(j);
  }
  return ChainModel(arm.name() + "_rotors", joints, arm.gravity());
}

Eigen::Isometry3d ur5_flange() {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.translation() = Vec3(0.0, 0.0823, 0.0);
  f.linear() = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  return f;
}

Eigen::Isometry3d ur5_tool(double length_m) { return ur5_flange() * Eigen::Translation3d(0.0, 0.0, length_m); }

SerialKinematicsConfig ur5_kinematics_config(Eigen::Index task_dim) {
  SerialKinematicsConfig c;
  c.tool = ur5_tool();
  c.task_dim = task_dim;
  const double turn = 2.0 * std::numbers::pi;
  c.lower_limit = JointVector::Constant(6, -turn);
  c.upper_limit = JointVector::Constant(6, turn);
  c.lower_limit[2] = -std::numbers::pi;
  c.upper_limit[2] = std::numbers::pi;
  return c;
}

JointVector ur5_down_pose() {
  JointVector q(6);
  q << 0.0, -1.2, 1.6, -1.97, -1.5708, 0.0;
  return q;
}

}  // namespace motion::control::test
