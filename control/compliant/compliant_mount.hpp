#pragma once

#include <Eigen/Geometry>

#include "control/models/spatial.hpp"

namespace motion::control {

/// The compliant sensor's mechanics: a rigid tool held to the robot's flange by springs and
/// dampers in six directions (three translations and three rotations, diagonal in the flange
/// frame about the compliance centre O), carrying the tool's mass. With the tool undeflected
/// its frame coincides with the flange frame at O.
///
/// The springs store U = ½ δpᵀ K δp + ½ θᵀ K_r θ, δp the compliance centre's displacement and θ
/// the rotation vector of the tool relative to the flange (both in flange axes); the forces on
/// the tool are the gradients of U (so an undamped mount conserves energy exactly), the
/// dampers oppose the relative twist.
struct CompliantMountParams {
  Vec3 stiffness_n_m{4.0e4, 4.0e4, 4.0e4};            ///< K, > 0
  Vec3 damping_n_s_m{10.0, 10.0, 10.0};               ///< D, ≥ 0
  Vec3 rotational_stiffness_nm_rad{150.0, 150.0, 150.0};  ///< K_r, > 0
  Vec3 rotational_damping_nm_s_rad{0.1, 0.1, 0.1};    ///< D_r, ≥ 0
  double tool_mass_kg = 4.0;                          ///< > 0
  Vec3 com_m{0.05, 0.0, -0.06};                       ///< tool's centre of mass from O, tool frame
  Mat3 inertia_kgm2 = Eigen::Vector3d(0.012, 0.015, 0.010).asDiagonal();  ///< about the CoM, tool frame
  Vec3 tcp_m{0.0, 0.0, -0.15};                        ///< tool centre point from O, tool frame
};

/// Where the flange's compliance centre is and how it moves (base frame).
struct FlangeMotion {
  Vec3 position_m = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 velocity_m_s = Vec3::Zero();
  Vec3 angular_velocity_rad_s = Vec3::Zero();
};

/// The tool as a free rigid body (base frame).
struct ToolState {
  Vec3 com_m = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Vec3 com_velocity_m_s = Vec3::Zero();
  Vec3 angular_velocity_rad_s = Vec3::Zero();
};

/// Time derivative of a ToolState, and the wrench the mount puts on the flange.
struct ToolRate {
  Vec3 com_velocity_m_s = Vec3::Zero();
  Vec3 com_acceleration_m_s2 = Vec3::Zero();
  Eigen::Vector4d orientation_rate = Eigen::Vector4d::Zero();  ///< quaternion (x, y, z, w) per s
  Vec3 angular_acceleration_rad_s2 = Vec3::Zero();
  Vec3 flange_force_n = Vec3::Zero();    ///< on the flange, base frame
  Vec3 flange_torque_nm = Vec3::Zero();  ///< on the flange about O, base frame
};

/// The tool state `h` seconds on along the rate `r` (an Euler stage of the plants' RK4: position,
/// velocities and orientation, the quaternion renormalised). RT-safe.
ToolState advance_tool(const ToolState& s, const ToolRate& r, double h) noexcept;

/// Rotation vector θ of a unit quaternion (|θ| ≤ π, the shortest way). RT-safe.
Vec3 rotation_vector(const Eigen::Quaterniond& q) noexcept;

class CompliantMount {
 public:
  /// Throws std::invalid_argument naming the first parameter that is non-finite or out of range.
  explicit CompliantMount(const CompliantMountParams& params);

  const CompliantMountParams& params() const noexcept { return params_; }

  /// Deflection of the tool relative to the flange: (δp; θ), flange axes. RT-safe.
  Vec6 deflection(const FlangeMotion& flange, const ToolState& tool) const noexcept;
  /// Position and velocity of the tool centre point (base frame). RT-safe.
  Vec3 tcp_position(const ToolState& tool) const noexcept;
  Vec3 tcp_velocity(const ToolState& tool) const noexcept;

  /// Rates of the tool under the mount, gravity and a force `tcp_force_n` acting at the TCP
  /// (base frame), with the reaction on the flange. RT-safe, allocation-free.
  ToolRate rate(const FlangeMotion& flange, const ToolState& tool, const Vec3& gravity_m_s2,
                const Vec3& tcp_force_n) const noexcept;

  /// The tool hanging at rest from a flange at rest under gravity (a fixed-point iteration on
  /// the tilt, which converges for any tilt the springs allow without toppling). RT-safe.
  ToolState equilibrium(const FlangeMotion& flange, const Vec3& gravity_m_s2) const noexcept;

  /// Kinetic energy of the tool, the springs' energy and the tool's potential energy in
  /// gravity (J). RT-safe.
  double energy(const FlangeMotion& flange, const ToolState& tool, const Vec3& gravity_m_s2) const noexcept;

 private:
  CompliantMountParams params_;
  Mat3 inertia_inverse_;
};

}  // namespace motion::control
