#include "control/compliant/compliant_chain_scenario.hpp"

#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/compliant/compliant_scenario.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/kinematics.hpp"

namespace motion::control {

namespace {

ChainModel with_rotors(const ChainModel& arm, double wrist_kgm2) {
  std::vector<ChainJointSpec> joints;
  for (Eigen::Index i = 0; i < arm.dof(); ++i) {
    joints.push_back(arm.spec(i));
    joints.back().armature_kgm2 = i < 3 ? kChainArmatureArm : wrist_kgm2;
  }
  return ChainModel(arm.name(), joints, arm.gravity(), "compliant chain scenario");
}

}  // namespace

Eigen::Isometry3d mount_on_flange() {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.translation() = Vec3(0.0, 0.0823, 0.0);
  f.linear() = (Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()) * Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()))
                   .toRotationMatrix();
  return f;
}

JointVector servo_axis_inertia(const CompliantChainRobotParams& p, const JointVector& q) {
  ChainDynamics dyn(p.chain);
  JointMatrix m;
  dyn.mass_matrix(q, m);
  ChainData data(p.chain);
  forward_kinematics(p.chain, q, data);
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints> j;
  jacobian(p.chain, data, p.mount_frame * p.mount.com_m, j);
  const Eigen::Isometry3d tool = tip_pose(p.chain, data, p.mount_frame);
  const Mat3 inertia = tool.linear() * p.mount.inertia_kgm2 * tool.linear().transpose();
  const JointMatrix rigid_tool = p.mount.tool_mass_kg * j.topRows<3>().transpose() * j.topRows<3>() +
                                 j.bottomRows<3>().transpose() * inertia * j.bottomRows<3>();
  return (m + rigid_tool).diagonal();
}

CompliantChainScenario chain_scenario(const ChainModel& arm, double wrist_rotor_kgm2) {
  CompliantChainScenario s(with_rotors(arm, wrist_rotor_kgm2));
  CompliantChainRobotParams& r = s.robot;
  const Eigen::Index n = r.chain.dof();
  for (Eigen::Index i = 0; i < n; ++i) {
    FrictionParams& f = r.friction.joint[i];
    f.coulomb_nm = i < 3 ? 2.0 : 0.5;     // N m
    f.viscous_nm_s = i < 3 ? 3.0 : 0.4;   // N m s/rad
    f.smoothing_rad_s = 1e-3;
  }
  r.mount_frame = mount_on_flange();
  // The gantry's mount, tool, servo (but its axes), sensor and integration.
  const CompliantScenario gantry = default_scenario();
  r.mount = gantry.robot.mount;
  r.sensor = gantry.robot.sensor;
  r.substeps = gantry.robot.substeps;
  r.servo = gantry.robot.servo;
  // The same encoder quantum at the TCP about 1 m from the axes: 1e-7 rad.
  r.servo.encoder_resolution_m = 1e-7;
  r.servo.force_limit_n.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) r.servo.force_limit_n[i] = r.chain.spec(i).effort_limit;

  // The start: the mount's axes the base's, its centre at start_mount_m, on the elbow-up branch
  // with the wrist pointing down.
  SerialKinematicsConfig kc;
  kc.tool = r.mount_frame;
  SerialKinematics kin(r.chain, kc);
  JointVector seed(6);
  seed << 0.3, -1.2, 1.6, -1.97, -std::numbers::pi / 2, 0.0;
  TaskPose start;
  start.position_m = s.start_mount_m;
  s.start_q.resize(n);
  const KinematicsStatus status = kin.inverse(start, seed, s.start_q);
  if (status != KinematicsStatus::kOk) throw std::runtime_error(std::string("compliant chain: start pose: ") + to_string(status));
  r.servo.axis_mass_kg = servo_axis_inertia(r, s.start_q);
  return s;
}

Vec3 start_tcp(const CompliantChainScenario& s) { return s.start_mount_m + s.robot.mount.tcp_m; }

ForceExperimentResult run_force_experiment(const CompliantChainScenario& scenario, const ForceExperimentConfig& config) {
  CompliantChainRobot probe(scenario.robot);
  probe.reset(scenario.start_q, config.seed);
  const ContactPlane plane(table_below(probe.tcp_position(), scenario.table_gap_m, scenario.table_stiffness_n_m,
                                       scenario.table_damping_ratio, scenario.table_friction,
                                       scenario.robot.mount.tool_mass_kg));
  CompliantChainRobot robot(scenario.robot, &plane);
  robot.reset(scenario.start_q, config.seed);
  return run_force_experiment(robot, config);
}

}  // namespace motion::control
