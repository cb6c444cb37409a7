#pragma once

#include <string>

#include "control/models/chain_model.hpp"

namespace motion::control {

/// Loads a serial chain from YAML:
///   name: two_link
///   gravity: [0, 0, -9.81]            # optional, m/s²
///   joints:
///     - name: shoulder
///       type: revolute                # or prismatic
///       origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
///       axis: [0, 0, 1]
///       armature: 0.0                 # optional, kg m²
///       effort_limit: 100             # optional
///       velocity_limit: 3             # optional
///       link:
///         name: upper_arm
///         mass: 10.0
///         com: [0.25, 0, 0]
///         inertia: {ixx: 1e-3, iyy: 0.2, izz: 0.2, ixy: 0, ixz: 0, iyz: 0}   # about the CoM
/// Throws ModelError with file:line:column and the element for malformed or invalid input.
ChainModel load_chain_yaml(const std::string& path);

/// As load_chain_yaml() from a string; `source` names it in error messages.
ChainModel load_chain_yaml_string(const std::string& text, const std::string& source);

}  // namespace motion::control
