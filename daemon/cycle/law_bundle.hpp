#pragma once

#include <memory>

#include "control/laws/controller.hpp"
#include "control/laws/regressor.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::daemon {

/// A control law with what it borrows: its own model of the machine and, for the regressor
/// laws, the regressor. Owned together by the group that runs it; built by the assembly.
struct LawBundle {
  std::unique_ptr<control::DynamicsModel> model;
  std::unique_ptr<control::Regressor> regressor;
  std::unique_ptr<control::Controller> law;
};

}  // namespace motion::daemon
