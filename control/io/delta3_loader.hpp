#pragma once

#include <string>

#include "control/models/delta3_robot.hpp"

namespace motion::control {

/// Loads a delta-3 robot file:
///   kind: delta3                    # required: what the file describes
///   name: report_delta              # optional
///   base_radius_m: 0.2              # geometry (control/kinematics/delta3_geometry.hpp)
///   platform_radius_m: 0.02
///   upper_arm_m: 0.2
///   forearm_m: 0.6
///   joint_min_rad: -1.5             # optional, with joint_max_rad and singularity_threshold
///   upper_arm_mass_kg: 0.15         # mass properties (control/models/delta3_inertia.hpp)
///   upper_arm_com_m: 0.15
///   upper_arm_inertia_kgm2: 0.003375
///   forearm_mass_kg: 0.05
///   forearm_elbow_share: 0.5        # optional
///   platform_mass_kg: 0.1
///   payload_kg: 0.0                 # optional
///   gravity_m_s2: 9.81              # optional
///   effort_limit_nm: 2.0
///   friction: {viscous_nm_s: 0.1, coulomb_nm: 0.0}   # optional, per joint
/// Throws ModelError with file:line:column of the offending value for malformed input, unknown
/// keys, non-finite numbers and impossible robots (a forearm too short to assemble, a negative
/// length, an inertia below m r²): the rules of delta3_geometry_problem and
/// delta3_inertia_problem, reported at the key they name.
Delta3Robot load_delta3_robot(const std::string& path);

/// As load_delta3_robot() from a string; `source` names it in error messages.
Delta3Robot load_delta3_robot_string(const std::string& text, const std::string& source);

}  // namespace motion::control
