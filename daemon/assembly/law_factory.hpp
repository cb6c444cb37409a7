#pragma once

#include <memory>
#include <string>

#include "config/config.hpp"
#include "control/laws/friction_feedforward.hpp"
#include "control/laws/impedance_params.hpp"
#include "control/models/dynamics_model.hpp"
#include "daemon/cycle/law_bundle.hpp"

namespace motion::daemon {

/// Builds `law` for the group on `model` (may be null for pid without feedforward), of its
/// kind (one file per kind under laws/). Set-up only; throws std::runtime_error naming group
/// and law when the law refuses its parameters (e.g. ωn ≤ 0) or needs a model that is missing.
LawBundle make_law(const config::Config& config, const config::GroupConfig& group, config::LawKind law,
                   std::unique_ptr<control::DynamicsModel> model);

/// What every law takes from the group's axes, in group order.
struct LawInputs {
  control::JointVector torque_limit_nm;
  control::FrictionFeedforwardConfig friction;  ///< enabled when the group asks for it
};
LawInputs law_inputs(const config::Config& config, const config::GroupConfig& group);

// One per law kind. `bundle.model` holds the model (may be null); each fills `bundle.law`.
void make_pid_law(const config::GroupConfig& group, const LawInputs& in, LawBundle& bundle);
void make_ctc_law(const config::GroupConfig& group, const LawInputs& in, LawBundle& bundle);
void make_robust_ctc_law(const config::GroupConfig& group, const LawInputs& in, LawBundle& bundle);
void make_adaptive_ctc_law(const config::GroupConfig& group, const LawInputs& in, LawBundle& bundle);
/// The compliant-sensor cell's force law with the group's learned feedforward file
/// (daemon/assembly/laws/compliant_force_law.cpp). Throws std::runtime_error when the group is
/// not a compliant gantry's or the file is refused.
void make_compliant_force_law(const config::Config& config, const config::GroupConfig& group, LawBundle& bundle);
/// The Cartesian impedance in the group's task kinematics (kinematics_factory.hpp), which it
/// keeps in `bundle.kinematics`; throws std::runtime_error when the group has none.
void make_impedance_law(const config::Config& config, const config::GroupConfig& group, const LawInputs& in,
                        LawBundle& bundle);

/// The law's parameters from the group's `impedance` section for a task of `task_dim` axes at the
/// configured period, with the axes' torque limits. Not validated (validate_impedance_config is
/// the law's own check; the config check runs it at load).
control::ImpedanceConfig impedance_config(const config::Config& config, const config::GroupConfig& group,
                                          const LawInputs& in, Eigen::Index task_dim);

/// The model a model-based law needs; throws std::runtime_error saying how to give one.
control::DynamicsModel& required_model(const config::GroupConfig& group, config::LawKind law, LawBundle& bundle);

}  // namespace motion::daemon
