#pragma once

#include "control/models/parameter_problem.hpp"

namespace motion::control {

/// Mass properties of a delta-3 for the lumped rigid model (control/models/delta3_rigid_model.hpp):
/// each upper arm a rigid link about its shoulder axis; each forearm split into a point mass
/// at its elbow (forearm_elbow_share of it) and the rest at the platform; platform and payload
/// one point mass at the platform centre.
struct Delta3Inertia {
  double upper_arm_mass_kg = 0.15;          ///< m_u ≥ 0, each arm
  double upper_arm_com_m = 0.15;            ///< r_u: shoulder to the upper arm's centre of mass
  double upper_arm_inertia_kgm2 = 0.003375;  ///< I_u about the shoulder axis (rotor included), ≥ m_u r_u²
  double forearm_mass_kg = 0.05;            ///< m_f ≥ 0, each forearm
  double forearm_elbow_share = 0.5;         ///< of m_f at the elbow, in [0, 1]; ½ keeps mass and centre
  double platform_mass_kg = 0.1;            ///< ≥ 0
  double payload_kg = 0.0;                  ///< ≥ 0
  double gravity_m_s2 = 9.81;               ///< ≥ 0, along −z

  /// Inertia each motor sees of its own arm: I_u + share·m_f·L_u².
  double arm_inertia_kgm2(double upper_arm_m) const noexcept {
    return upper_arm_inertia_kgm2 + forearm_elbow_share * forearm_mass_kg * upper_arm_m * upper_arm_m;
  }
  /// First moment of the arm about its shoulder: m_u r_u + share·m_f·L_u (kg m).
  double arm_first_moment_kgm(double upper_arm_m) const noexcept {
    return upper_arm_mass_kg * upper_arm_com_m + forearm_elbow_share * forearm_mass_kg * upper_arm_m;
  }
  /// Everything that moves with the platform: platform, payload, 3 (1 − share) m_f.
  double platform_total_kg() const noexcept {
    return platform_mass_kg + payload_kg + 3.0 * (1.0 - forearm_elbow_share) * forearm_mass_kg;
  }
};

/// Empty if the parameters are physical, else the first parameter at fault and why. Set-up code.
ParameterProblem delta3_inertia_problem(const Delta3Inertia& inertia);

}  // namespace motion::control
