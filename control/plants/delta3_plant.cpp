#include "control/plants/delta3_plant.hpp"

#include <stdexcept>

namespace motion::control {
namespace {

JointFriction three_joints(const FrictionParams& f) {
  if (!f.valid()) throw std::invalid_argument("delta3 plant: invalid joint friction");
  JointFriction out;
  for (int i = 0; i < 3; ++i) out.joint[i] = f;
  return out;
}

}  // namespace

Delta3Plant::Delta3Plant(const Delta3Robot& robot)
    : model_(robot.geometry, robot.inertia), rigid_(model_, three_joints(robot.joint_friction)) {}

Delta3Plant::Delta3Plant(const Delta3Robot& robot, const JointFriction& friction)
    : model_(robot.geometry, robot.inertia), rigid_(model_, friction) {
  for (int i = 0; i < 3; ++i) {
    if (!friction.joint[i].valid()) throw std::invalid_argument("delta3 plant: invalid joint friction");
  }
}

KinematicsStatus Delta3Plant::tcp_position(Vec3& p) const noexcept {
  const JointVector& q = rigid_.position();
  if (!q.allFinite()) return KinematicsStatus::kNonFinite;
  return model_.kinematics().forward_position(q.head<3>(), p);
}

}  // namespace motion::control
