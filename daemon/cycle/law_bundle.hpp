#pragma once

#include <memory>

#include "control/compliant/compliant_force_law.hpp"
#include "control/kinematics/kinematics.hpp"
#include "control/laws/cartesian_impedance.hpp"
#include "control/laws/controller.hpp"
#include "control/laws/regressor.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::daemon {

/// A control law with what it borrows: its own model of the machine, for the regressor laws
/// the regressor, for the Cartesian impedance its own kinematics. Owned together by the group
/// that runs it; built by the assembly.
struct LawBundle {
  std::unique_ptr<control::DynamicsModel> model;
  std::unique_ptr<control::Regressor> regressor;
  std::unique_ptr<control::Kinematics> kinematics;
  std::unique_ptr<control::Controller> law;
  /// `law` itself when it is the Cartesian impedance (the group feeds it the wrench and passes
  /// it the impedance commands), else null.
  control::CartesianImpedance* impedance = nullptr;
  /// `law` itself when it is the compliant cell's force law (a position law: the group feeds it
  /// the sensor's displacement, sends its position command, passes it the force targets).
  control::CompliantForceLaw* compliant = nullptr;
};

}  // namespace motion::daemon
