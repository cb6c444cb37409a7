#pragma once

#include <memory>

#include "config/config.hpp"
#include "control/laws/controller.hpp"
#include "control/laws/regressor.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::daemon {

/// A control law with what it borrows: its own model of the machine and, for the regressor
/// laws, the regressor. Owned together by the group that runs it.
struct LawBundle {
  std::unique_ptr<control::DynamicsModel> model;
  std::unique_ptr<control::Regressor> regressor;
  std::unique_ptr<control::Controller> law;
};

/// Builds the group's configured law (pid, ctc, robust_ctc, adaptive_ctc) on `model` (may be
/// null for pid without feedforward). Set-up only; throws std::runtime_error naming the group
/// when the law refuses its parameters (e.g. ωn ≤ 0) or needs a model that is missing.
LawBundle make_law(const config::Config& config, const config::GroupConfig& group,
                   std::unique_ptr<control::DynamicsModel> model);

}  // namespace motion::daemon
