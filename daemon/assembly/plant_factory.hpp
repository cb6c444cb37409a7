#pragma once

#include <memory>
#include <string>

#include "config/config.hpp"
#include "control/models/chain_model.hpp"
#include "control/models/delta3_robot.hpp"
#include "control/models/dynamics_model.hpp"
#include "control/models/friction.hpp"
#include "control/plants/plant.hpp"

namespace motion::daemon {

/// The simulated machine of a bus with the axes' true friction, of its plant's kind (one file
/// per kind under plants/). Set-up only; throws std::runtime_error naming the bus.
std::unique_ptr<control::Plant> make_plant(const config::Config& config, const config::BusConfig& bus,
                                           const control::JointFriction& friction);

/// The rigid-body model of a simulated bus's machine, for a control law (each law gets its own
/// instance): the plant's own model for rigid plants, the rigid approximation (rotors
/// included) for the elastic arm. Set-up only; throws std::runtime_error naming the bus.
std::unique_ptr<control::DynamicsModel> make_model(const config::Config& config, const config::BusConfig& bus);

// One per plant kind.
std::unique_ptr<control::Plant> make_rigid_2link_plant(const control::JointFriction& friction);
std::unique_ptr<control::Plant> make_flexible_2link_plant(const config::BusConfig& bus);
std::unique_ptr<control::Plant> make_chain_plant(const config::Config& config, const config::BusConfig& bus,
                                                 const control::JointFriction& friction);
std::unique_ptr<control::Plant> make_delta3_plant(const config::Config& config, const config::BusConfig& bus,
                                                  const control::JointFriction& friction);
std::unique_ptr<control::DynamicsModel> make_two_link_model();
std::unique_ptr<control::DynamicsModel> make_chain_model(const config::Config& config, const config::BusConfig& bus);
std::unique_ptr<control::DynamicsModel> make_delta3_model(const config::Config& config, const config::BusConfig& bus);

/// The robot file a `plant: chain` bus names, loaded (URDF or YAML by its extension).
control::ChainModel load_robot(const config::Config& config, const config::BusConfig& bus);
/// The robot file a `plant: delta3` bus names (`kind: delta3`); a URDF or a file of another
/// kind is refused, the robot file's own line and column in the message.
control::Delta3Robot load_delta3(const config::Config& config, const config::BusConfig& bus);
/// The same from any robot file as written in the config; `owner` starts the message
/// ("group 'arm': model").
control::ChainModel load_chain_file(const config::Config& config, const std::string& file, const std::string& owner);
control::Delta3Robot load_delta3_file(const config::Config& config, const std::string& file, const std::string& owner);
/// A robot file's path as written in the config, relative to the config file's folder.
std::string resolve_robot_path(const config::Config& config, const std::string& robot);

}  // namespace motion::daemon
