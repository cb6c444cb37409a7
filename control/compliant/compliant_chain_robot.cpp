#include "control/compliant/compliant_chain_robot.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

namespace {

SerialKinematicsConfig virtual_tcp_frame(const CompliantChainRobotParams& p) {
  SerialKinematicsConfig c;
  c.tool = p.mount_frame * Eigen::Translation3d(p.mount.tcp_m);
  c.task_dim = 6;
  return c;
}

}  // namespace

Vec6 to_base_axes(const Mat3& rotation, const Vec6& s) noexcept {
  Vec6 out;
  out.head<3>() = rotation * s.head<3>();
  out.tail<3>() = rotation * s.tail<3>();
  return out;
}

CompliantChainRobot::CompliantChainRobot(const CompliantChainRobotParams& params, const ContactPlane* contact)
    : params_(params),
      plant_(params.chain, params.friction, params.mount, params.mount_frame, contact),
      servo_(params.chain.dof(), params.servo),
      sensor_(params.sensor),
      kinematics_(params.chain, virtual_tcp_frame(params)) {
  if (params.substeps < 1) throw std::invalid_argument("compliant chain: substeps must be >= 1");
  const Eigen::Index n = params.chain.dof();
  for (JointVector* v : {&rest_, &command_, &force_, &encoders_}) v->setZero(n);
  reset(JointVector::Zero(n), params.sensor.seed);
}

TaskPose CompliantChainRobot::virtual_tcp_pose(const JointVector& q) noexcept {
  TaskPose pose;
  kinematics_.forward(q, pose);
  return pose;
}

void CompliantChainRobot::reset(const JointVector& q, std::uint64_t seed) noexcept {
  rest_ = q;
  command_ = q;
  plant_.reset(q, JointVector::Zero(q.size()));
  held_rotation_ = virtual_tcp_pose(q).rotation;
  rest_displacement_ = to_base_axes(plant_.flange().rotation, plant_.sensor_displacement());
  servo_.reset(q, plant_.holding_torque());
  sensor_.reseed(seed);
}

RobotReading CompliantChainRobot::read() noexcept {
  RobotReading r;
  const double quantum = params_.servo.encoder_resolution_m;
  for (Eigen::Index i = 0; i < encoders_.size(); ++i) encoders_[i] = quantum * std::round(plant_.position()[i] / quantum);
  r.joints = encoders_;
  const TaskPose pose = virtual_tcp_pose(encoders_);
  r.arm_m = pose.position_m;
  // The virtual TCP's frame has the mount's axes: the sensor's reading turns with it.
  const Vec6 s = plant_.sensor_displacement();
  r.displacement = to_base_axes(pose.rotation, sensor_.read(s));
  r.true_displacement = to_base_axes(plant_.flange().rotation, s) - rest_displacement_;
  r.true_tcp_m = plant_.virtual_tcp() + r.true_displacement.head<3>();
  const ContactForce c = plant_.contact();
  r.contact_force_n = c.force_n;
  r.in_contact = c.in_contact;
  return r;
}

void CompliantChainRobot::cycle(const JointVector& q_c) noexcept {
  command_ = q_c;
  servo_.command(command_);
  const double h = servo_.servo_period_s() / params_.substeps;
  for (int tick = 0; tick < params_.servo.ticks_per_interface; ++tick) {
    force_ = servo_.update(tick, plant_.position());
    for (int s = 0; s < params_.substeps; ++s) plant_.step(h, force_);
  }
}

void CompliantChainRobot::cycle_tcp(const Vec3& x_m) noexcept {
  TaskPose target;
  target.position_m = x_m;
  target.rotation = held_rotation_;
  JointVector q = command_;
  kinematics_.inverse(target, command_, q);  // q stays the last command when there is no solution
  cycle(q);
}

void CompliantChainRobot::tare(const Vec6& offset) noexcept {
  const TaskPose pose = virtual_tcp_pose(encoders_);
  sensor_.tare(to_base_axes(pose.rotation.transpose(), offset));
}

Eigen::MatrixXd CompliantChainRobot::joint_path(const Eigen::MatrixXd& x_m) {
  Eigen::MatrixXd out(rest_.size(), x_m.cols());
  JointVector seed = rest_, q = rest_;
  TaskPose target;
  target.rotation = held_rotation_;
  for (Eigen::Index k = 0; k < x_m.cols(); ++k) {
    target.position_m = x_m.col(k);
    const KinematicsStatus status = kinematics_.inverse(target, seed, q);
    if (status != KinematicsStatus::kOk) {
      throw std::runtime_error("compliant chain: sample " + std::to_string(k) + " of the path: " + to_string(status));
    }
    out.col(k) = q;
    seed = q;
  }
  return out;
}

}  // namespace motion::control
