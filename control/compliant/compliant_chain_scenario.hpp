#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/compliant/compliant_chain_robot.hpp"
#include "control/compliant/force_experiment.hpp"

namespace motion::control {

/// The compliant-sensor study's cell on the 6-axis chain, stated once: the UR5 carrying the
/// gantry scenario's mount and tool at its flange, its joints under the same standard servo
/// (interface period, delay, interpolation, loop gains), the same sensor and table; the arm at
/// rest at a start pose where the tool hangs with the mount's axes the base's. Offline set-up.
struct CompliantChainScenario {
  explicit CompliantChainScenario(const ChainModel& arm) : robot(arm) {}
  CompliantChainRobotParams robot;
  Vec3 start_mount_m{0.40, 0.15, 0.30};  ///< the compliance centre at the start (base frame)
  JointVector start_q;                   ///< the joints there (inverse kinematics)
  // The table under the tool (contact experiments), as the gantry's.
  double table_stiffness_n_m = 2.0e6;
  double table_damping_ratio = 0.2;
  double table_friction = 0.2;
  double table_gap_m = 1.0e-3;
};

/// Rotor inertia reflected through the gears (J_r N², N = 101): what the drives of the
/// shoulder and elbow (the first three joints) and of the wrist carry besides the links (kg m²).
inline constexpr double kChainArmatureArm = 0.40;
inline constexpr double kChainArmatureWrist = 0.12;

/// The chain scenario on `arm` (config/robots/ur5.urdf): its joints get the armature above (the
/// wrist's `wrist_rotor_kgm2`, for studying what the wrist's inertia does) and joint friction;
/// the mount sits on the flange (tool0) with its z turned over, so the tool hangs along −z from
/// a flange pointing down. Throws std::runtime_error when the start pose is out of reach.
CompliantChainScenario chain_scenario(const ChainModel& arm, double wrist_rotor_kgm2 = kChainArmatureWrist);

/// Where the mount sits in ur5.urdf's last link: tool0 (0.0823 m along wrist_3_link's y, z out
/// of the flange) turned over about x, so a flange pointing down holds the mount's z up, as on
/// the gantry.
Eigen::Isometry3d mount_on_flange();

/// The start pose's TCP (the undeflected tool's).
Vec3 start_tcp(const CompliantChainScenario& s);

/// The servo's per-axis inertia M̂ (the drive's tuning): the diagonal of the joint-space
/// inertia at `q` of the arm (links and rotors) with the tool fixed rigidly at the flange,
/// M(q) + m J_cᵀ J_c + J_ωᵀ I J_ω (J_c the Jacobian of the tool's centre of mass): the
/// gantry's rule (carriage plus tool) on every joint.
JointVector servo_axis_inertia(const CompliantChainRobotParams& p, const JointVector& q);

/// The contact experiment on the chain: the table `table_gap_m` under the TCP at the start.
ForceExperimentResult run_force_experiment(const CompliantChainScenario& scenario, const ForceExperimentConfig& config);

}  // namespace motion::control
