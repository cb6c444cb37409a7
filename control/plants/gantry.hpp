#pragma once

#include "control/models/friction.hpp"
#include "control/models/spatial.hpp"

namespace motion::control {

/// A Cartesian 3-axis gantry: three stacked prismatic axes x, y, z along the base axes, each
/// driven by a linear motor. Axis x carries the y and z carriages, y carries z, so the mass each
/// motor moves is its own carriage plus everything it carries:
///   M_i q̈_i = u_i + f_i − F_f,i(q̇_i) − M_z g δ_iz,
/// with u the motor forces, f a force on the flange (the z carriage's tool plate) from whatever
/// hangs on it, F_f the axis friction. The flange never rotates. Friction parameters are in N
/// and N s/m here (the joint friction model with prismatic units).
struct GantryParams {
  Vec3 moving_mass_kg{60.0, 35.0, 20.0};  ///< per axis, > 0
  JointFriction friction{};              ///< axes 0–2
  double gravity_m_s2 = 9.81;            ///< acts along −z
};

/// q̈ of the gantry for axis velocities `qd_m_s`, motor forces and a flange force (base axes).
/// RT-safe.
Vec3 gantry_acceleration(const GantryParams& params, const Vec3& qd_m_s, const Vec3& motor_force_n,
                         const Vec3& flange_force_n) noexcept;

/// Kinetic energy Σ ½ M_i q̇_i² (each carriage moves with every axis that carries it, the axes
/// are orthogonal) plus the potential energy of everything the z axis lifts (J). RT-safe.
double gantry_energy(const GantryParams& params, const Vec3& q_m, const Vec3& qd_m_s) noexcept;

/// Checks the parameters; throws std::invalid_argument naming the first bad one. Set-up code.
void validate(const GantryParams& params);

}  // namespace motion::control
