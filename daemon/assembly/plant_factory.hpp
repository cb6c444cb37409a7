#pragma once

#include <memory>
#include <string>

#include "config/config.hpp"
#include "control/models/dynamics_model.hpp"
#include "control/models/friction.hpp"
#include "control/plants/plant.hpp"

namespace motion::daemon {

/// The rigid-body model of a simulated bus's machine: the plant's own model for rigid plants,
/// the rigid approximation (rotors included) for the elastic arm. A control law gets its own
/// instance. Set-up only; throws std::runtime_error naming the bus on a bad robot file.
std::unique_ptr<control::DynamicsModel> make_model(const config::Config& config, const config::BusConfig& bus);

/// The simulated machine of a bus with the axes' true friction. Set-up only.
std::unique_ptr<control::Plant> make_plant(const config::Config& config, const config::BusConfig& bus,
                                           const control::JointFriction& friction);

/// A robot file's path as written in the config, relative to the config file's folder.
std::string resolve_robot_path(const config::Config& config, const std::string& robot);

}  // namespace motion::daemon
