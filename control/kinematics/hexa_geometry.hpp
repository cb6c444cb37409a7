#pragma once

#include "control/models/parameter_problem.hpp"

namespace motion::control {

/// The 6-DOF "hexa" delta: six rotary arms of the delta-3 kind driving a platform that
/// translates and turns. Base frame at the centre of the base, z up. Arms come in three pairs
/// k = 0, 1, 2 around φ_k = 2πk/3: arm 2k sits at φ_k − γ_b and arm 2k+1 at φ_k + γ_b, each
/// turning in the vertical plane through its shoulder and the z axis (radial unit aᵢ):
///   shoulderᵢ = R_b aᵢ,  elbowᵢ = R_b aᵢ + L_u (cos θᵢ aᵢ + sin θᵢ z),
/// θᵢ from the horizontal, positive up. Platform joint i is at p + R cᵢ, cᵢ = R_p (cos ψᵢ,
/// sin ψᵢ, 0) with ψ = φ_k ∓ γ_p as for the shoulders; |elbowᵢ − (p + R cᵢ)| = L_f.
/// With γ_p ≠ γ_b the two forearms of a pair lean against each other, which is what gives the
/// platform its turning stiffness.
struct HexaGeometry {
  double base_radius_m = 0.2;               ///< R_b > 0
  double base_half_angle_rad = 0.2617993877991494;  ///< γ_b: 15°
  double platform_radius_m = 0.06;          ///< R_p > 0
  double platform_half_angle_rad = 0.7853981633974483;  ///< γ_p: 45°
  double upper_arm_m = 0.2;                 ///< L_u > 0
  double forearm_m = 0.6;                   ///< L_f, long enough for the home pose
  double joint_min_rad = -1.5;
  double joint_max_rad = 1.2;
  double singularity_threshold = 0.02;      ///< in (0, 1), on HexaKinematics' measure
  int fk_max_iterations = 25;               ///< Newton–Raphson cap
  double fk_tolerance_m = 1e-14;            ///< on max |‖wᵢ‖ − L_f|
};

/// Empty if the geometry can be built, else the parameter at fault and why. Set-up code.
ParameterProblem hexa_geometry_problem(const HexaGeometry& geometry);

}  // namespace motion::control
