#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/loader.hpp"
#include "control/models/dynamics_model.hpp"
#include "control/models/friction.hpp"

namespace motion::daemon {

/// The bus whose axes are exactly the group's, in order; null when there is none.
const config::BusConfig* group_bus(const config::Config& config, const config::GroupConfig& group);

/// The robot file the group's laws and kinematics read, as written in the config: the group's
/// `model:`, else the robot of its bus (plant chain or delta3); empty when neither names one.
/// The file is a delta-3 file when the bus's plant is delta3, else a serial chain (URDF or YAML).
std::string model_file(const config::Config& config, const config::GroupConfig& group);

/// The law's model of the machine (each call a new instance, one per law).
///  * `model: FILE`: that file's rigid-body model, whatever the plant is built from — the plant
///    and the controller's knowledge of it kept apart, as on a real machine.
///  * otherwise, on a simulated bus: the plant's own model family (it covers the whole chain,
///    so the group must be the bus's axes); on a CANopen or EtherCAT bus: the robot the bus
///    names (`plant: chain`), else independent axes when every axis gives its inertia.
/// Null when there is none. Set-up only; throws std::runtime_error naming the file.
std::unique_ptr<control::DynamicsModel> group_model(const config::Config& config, const config::GroupConfig& group);

/// The friction the group's own model file states (each joint's URDF <dynamics friction
/// damping>), for friction feedforward; nullopt when the group has no chain `model:` (the
/// feedforward then takes the axes' friction). Set-up only.
std::optional<control::JointFriction> model_friction(const config::Config& config, const config::GroupConfig& group);

/// The loader's check of every group's `model:`: the group's axes are one bus's axes, the file
/// loads as the kind the bus's plant needs, and its joints match the plant's (count; for a
/// chain plant each joint's name and type; revolute for the two-link plants). Reported at
/// `groups[i].model`, with the robot file's own line and column where it is the file's fault.
std::vector<config::Finding> check_group_models(const config::Config& config);

}  // namespace motion::daemon
