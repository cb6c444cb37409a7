#include "control/compliant/compliant_robot.hpp"

#include <stdexcept>

namespace motion::control {

CompliantRobot::CompliantRobot(const CompliantRobotParams& params, const ContactPlane* contact)
    : params_(params), plant_(params.gantry, params.mount, contact), servo_(3, params.servo), sensor_(params.sensor) {
  if (params.substeps < 1) throw std::invalid_argument("compliant robot: substeps must be >= 1");
  command_.setZero(3);
  force_.setZero(3);
  rest_.setZero(3);
  reset(JointVector::Zero(3), params.sensor.seed);
}

void CompliantRobot::reset(const JointVector& q_m, std::uint64_t seed) noexcept {
  const JointVector q = q_m.head<3>();
  rest_ = q;
  plant_.reset(q, JointVector::Zero(3));
  rest_displacement_ = plant_.displacement();
  // The z motor carries its carriage and the tool.
  JointVector hold = JointVector::Zero(3);
  hold[2] = (params_.gantry.moving_mass_kg[2] + params_.mount.tool_mass_kg) * params_.gantry.gravity_m_s2;
  servo_.reset(q, hold);
  sensor_.reseed(seed);
}

RobotReading CompliantRobot::read() noexcept {
  RobotReading r;
  const double quantum = params_.servo.encoder_resolution_m;
  const Vec3 q = (plant_.position().head<3>() / quantum).array().round().matrix() * quantum;
  r.arm_m = q + tcp_offset();
  r.joints = q;
  const Vec6 s = plant_.displacement();
  r.displacement = sensor_.read(s);
  r.true_displacement = s - rest_displacement_;
  r.true_tcp_m = plant_.virtual_tcp() + r.true_displacement.head<3>();
  const ContactForce c = plant_.contact();
  r.contact_force_n = c.force_n;
  r.in_contact = c.in_contact;
  return r;
}

void CompliantRobot::cycle(const JointVector& q_c) noexcept {
  command_ = q_c.head<3>();
  servo_.command(command_);
  const double h = servo_.servo_period_s() / params_.substeps;
  for (int tick = 0; tick < params_.servo.ticks_per_interface; ++tick) {
    force_ = servo_.update(tick, plant_.position());
    for (int s = 0; s < params_.substeps; ++s) plant_.step(h, force_);
  }
}

}  // namespace motion::control
