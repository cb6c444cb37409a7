#pragma once

#include "control/models/parameter_problem.hpp"

namespace motion::control {

/// The delta-3 (Clavel) robot's geometry, in the convention every delta3 class uses:
/// base frame at the centre of the base, z up; arm i = 0, 1, 2 in the vertical plane at
/// φᵢ = 2πi/3 from +x, radial unit uᵢ = (cos φᵢ, sin φᵢ, 0); shoulder at R_b uᵢ; θᵢ the upper
/// arm's angle from the horizontal, positive up:
///   elbowᵢ = R_b uᵢ + L_u (cos θᵢ uᵢ + sin θᵢ z).
/// The platform does not rotate; at position p its joint i is at p + R_p uᵢ, and
/// |elbowᵢ − (p + R_p uᵢ)| = L_f.
struct Delta3Geometry {
  double base_radius_m = 0.2;      ///< R_b > 0
  double platform_radius_m = 0.02;  ///< R_p ≥ 0
  double upper_arm_m = 0.2;        ///< L_u > 0
  double forearm_m = 0.6;          ///< L_f > R_b + L_u − R_p (see validate_delta3_geometry)
  double joint_min_rad = -1.5;     ///< lower joint limit, > −π
  double joint_max_rad = 1.2;      ///< upper joint limit, > joint_min_rad, < π
  /// A pose whose singularity measure (Delta3Kinematics::singularity) falls below this counts
  /// as singular; in (0, 1).
  double singularity_threshold = 0.05;
};

/// Empty if the geometry can be built, else the first parameter at fault and why. A forearm
/// must be longer than R_b + L_u − R_p, or the robot cannot hang its platform below the base
/// with its upper arms horizontal (its home pose). Set-up code.
ParameterProblem delta3_geometry_problem(const Delta3Geometry& geometry);

}  // namespace motion::control
