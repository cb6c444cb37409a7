#pragma once

#include <memory>

#include "config/config.hpp"
#include "control/models/dynamics_model.hpp"
#include "daemon/cycle/axis_group.hpp"
#include "daemon/cycle/group_params.hpp"

namespace motion::daemon {

/// Group `index` of the config as the cycle takes it: each axis's limits and drive mode, the
/// staleness rule of its bus, the program when it runs this group. Set-up only; throws
/// std::runtime_error for a group the cycle cannot hold.
GroupParams group_params(const config::Config& config, std::size_t index);

/// The law's model of the machine. On a simulated bus: the plant's model family (it covers the
/// whole chain, so the group must be the bus's axes). On a CANopen bus: the robot the bus names
/// (`plant: chain`), else independent axes when every axis of the group gives its inertia.
/// Null when there is none.
std::unique_ptr<control::DynamicsModel> group_model(const config::Config& config, const config::GroupConfig& group);

/// The group with every prepared law (prepared_laws), not yet bound to a process image.
std::unique_ptr<AxisGroup> make_group(const config::Config& config, std::size_t index);

}  // namespace motion::daemon
