#pragma once

#include <string>

#include "control/kinematics/delta3_geometry.hpp"
#include "control/models/delta3_inertia.hpp"
#include "control/models/friction.hpp"

namespace motion::control {

/// Everything a delta-3 robot file (`kind: delta3`) describes: what the kinematics, the rigid
/// model, the plant's friction and the drives' limits are built from.
struct Delta3Robot {
  std::string name = "delta3";
  Delta3Geometry geometry;
  Delta3Inertia inertia;
  FrictionParams joint_friction;  ///< the same for each of the three joints
  double effort_limit_nm = 0.0;   ///< drive torque limit per joint, > 0
};

}  // namespace motion::control
