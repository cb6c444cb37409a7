#include <filesystem>
#include <stdexcept>

#include "control/io/urdf_loader.hpp"
#include "control/io/yaml_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/plants/chain_plant.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {

std::string resolve_robot_path(const config::Config& config, const std::string& robot) {
  const std::filesystem::path p(robot);
  if (p.is_absolute() || config.source.empty() || config.source.front() == '<') return robot;
  return (std::filesystem::path(config.source).parent_path() / p).string();
}

control::ChainModel load_chain_file(const config::Config& config, const std::string& file, const std::string& owner) {
  const std::string path = resolve_robot_path(config, file);
  try {
    if (path.ends_with(".urdf") || path.ends_with(".xml")) return control::load_urdf(path);
    return control::load_chain_yaml(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(owner + " '" + file + "': " + e.what());
  }
}

control::ChainModel load_robot(const config::Config& config, const config::BusConfig& bus) {
  return load_chain_file(config, bus.robot, "bus '" + bus.name + "': robot");
}

std::unique_ptr<control::Plant> make_chain_plant(const config::Config& config, const config::BusConfig& bus,
                                                 const control::JointFriction& friction) {
  return std::make_unique<control::ChainPlant>(load_robot(config, bus), friction);
}

std::unique_ptr<control::DynamicsModel> make_chain_model(const config::Config& config, const config::BusConfig& bus) {
  auto model = std::make_unique<control::ChainDynamics>(load_robot(config, bus));
  if (static_cast<std::size_t>(model->dof()) != bus.axes.size()) {
    throw std::runtime_error("bus '" + bus.name + "': robot '" + bus.robot + "' has " + std::to_string(model->dof()) +
                             " joints but the bus lists " + std::to_string(bus.axes.size()) + " axes");
  }
  return model;
}

}  // namespace motion::daemon
