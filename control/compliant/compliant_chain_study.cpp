// The compliant-sensor study with the UR5 as the sensor's carrier.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "control/compliant/compliant_chain_scenario.hpp"
#include "control/compliant/study_carrier.hpp"

namespace motion::control {

namespace {

/// "a/b/c…" to three decimals.
std::string joints_text(const JointVector& v) {
  std::string out;
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.3f", v[i]);
    out += (i > 0 ? "/" : "") + std::string(buf);
  }
  return out;
}

/// The smallest inverse condition of the chain's Jacobian (σ of [J_v; L J_ω]) over every sample.
double worst_conditioning(const CompliantChainRobotParams& p, const Eigen::MatrixXd& q) {
  SerialKinematicsConfig kc;
  kc.tool = p.mount_frame;
  SerialKinematics kin(p.chain, kc);
  double worst = 1.0;
  for (Eigen::Index k = 0; k < q.cols(); ++k) worst = std::min(worst, kin.singularity(JointVector(q.col(k))).inverse_condition);
  return worst;
}

}  // namespace

StudyResult run_compliant_chain_study(const StudyOptions& opt, const ChainModel& arm, double wrist_rotor_kgm2) {
  CompliantChainScenario sc = chain_scenario(arm, wrist_rotor_kgm2);
  sc.robot.servo.command_filter_s = opt.interface_filter_s;
  CompliantChainRobot robot(sc.robot);
  robot.reset(sc.start_q, opt.seed);
  const double period = robot.period_s();
  const Vec3 p0 = start_tcp(sc);

  StudyCarrier c;
  c.robot = &robot;
  c.q0 = sc.start_q;
  c.tcp0 = p0;
  {
    const CompliantMountParams& m = sc.robot.mount;
    const ServoParams& v = sc.robot.servo;
    double worst = 1.0;
    for (const Eigen::MatrixXd& path : {back_and_forth_z(p0, period), axis_by_axis(p0, period),
                                        back_and_forth_z_slow(p0, period), unseen_path(p0, period)}) {
      worst = std::min(worst, worst_conditioning(sc.robot, robot.joint_path(path)));
    }
    char buf[768];
    std::snprintf(buf, sizeof buf,
                  "cell: UR5 (ur5.urdf, rotors %.2f/%.2f kg m^2 on the arm/wrist joints), start q0 = %s rad, mount centre "
                  "(%.0f, %.0f, %.0f) mm with its axes the base's, TCP paths' worst inverse condition %.3f; servo P(%.0f "
                  "1/s)-PI at %.0f Hz behind a %.0f Hz interface, %d cycles of delay, M^ = %s kg m^2 (arm and rigid tool at "
                  "q0); %.1f kg tool on a 6-D mount (%.3g N/m, %.3g N m/rad), CoM (%.0f, %.0f, %.0f) mm from the compliance "
                  "centre; sensor noise %.3g um / %.3g urad in the flange's axes, reported in the base's",
                  kChainArmatureArm, wrist_rotor_kgm2, joints_text(sc.start_q).c_str(), 1e3 * sc.start_mount_m.x(),
                  1e3 * sc.start_mount_m.y(), 1e3 * sc.start_mount_m.z(), worst, v.position_gain_1_s,
                  v.ticks_per_interface / v.interface_period_s, 1.0 / v.interface_period_s, v.delay_cycles,
                  joints_text(v.axis_mass_kg).c_str(), m.tool_mass_kg, m.stiffness_n_m.z(),
                  m.rotational_stiffness_nm_rad.y(), 1e3 * m.com_m.x(), 1e3 * m.com_m.y(), 1e3 * m.com_m.z(),
                  1e6 * sc.robot.sensor.noise_m, 1e6 * sc.robot.sensor.noise_rad);
    c.description = buf;
  }
  c.robot_name = kCompliantChainRobot;
  for (Eigen::Index i = 0; i < sc.robot.chain.dof(); ++i) c.axis_names.push_back(sc.robot.chain.spec(i).name);
  c.mount = sc.robot.mount;
  c.sensor = sc.robot.sensor;
  c.encoder_resolution = sc.robot.servo.encoder_resolution_m;
  c.table_stiffness_n_m = sc.table_stiffness_n_m;
  // Each joint's servo is its own loop: the robot level is per joint, as the manufacturer's
  // interface is (a coupled 6×6 filter regressed from two trajectories is free in the joint
  // directions they barely excite).
  c.robot_level_per_axis = true;
  // At the gantry's multisine the wrist's drives (28 N m) saturate under the robot level's
  // boost: the measured response then shows the distortion at harmonics of 2 Hz that a
  // quarter of it does not.
  c.multisine_scale = 0.25;
  // The joints for a TCP path by inverse kinematics (the start's orientation held); the robot
  // level regulates the joints the encoders report.
  c.axes_for = [&](const Eigen::MatrixXd& x) { return robot.joint_path(x); };
  c.axis_response = [](const CellRun& r) { return r.joints(); };
  c.quiet_cell = [&]() -> std::unique_ptr<CompliantCell> {
    CompliantChainRobotParams quiet_params = sc.robot;
    quiet_params.sensor.noise_m = 0.0;
    quiet_params.sensor.noise_rad = 0.0;
    auto quiet = std::make_unique<CompliantChainRobot>(quiet_params);
    quiet->reset(sc.start_q, opt.seed);
    quiet->sensor().tare(robot.sensor().tare_offset());
    return quiet;
  };
  c.press = [&](const ForceExperimentConfig& fc) { return run_force_experiment(sc, fc); };
  return run_study(c, opt);
}

}  // namespace motion::control
