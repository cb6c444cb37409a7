#include <stdexcept>

#include "control/io/delta3_loader.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "control/plants/delta3_plant.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {

control::Delta3Robot load_delta3_file(const config::Config& config, const std::string& file, const std::string& owner) {
  const std::string path = resolve_robot_path(config, file);
  const std::string where = owner + " '" + file + "': ";
  if (path.ends_with(".urdf") || path.ends_with(".xml")) {
    throw std::runtime_error(where + "a URDF describes a serial chain (plant: chain); plant delta3 needs a robot file "
                                     "with 'kind: delta3'");
  }
  try {
    return control::load_delta3_robot(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + e.what());
  }
}

control::Delta3Robot load_delta3(const config::Config& config, const config::BusConfig& bus) {
  return load_delta3_file(config, bus.robot, "bus '" + bus.name + "': robot");
}

std::unique_ptr<control::Plant> make_delta3_plant(const config::Config& config, const config::BusConfig& bus,
                                                  const control::JointFriction& friction) {
  return std::make_unique<control::Delta3Plant>(load_delta3(config, bus), friction);
}

// The laws get model (b), the rigid model by virtual work, from the same file the plant is
// built from: the report's simplified model (a) is what motion-sim's delta study shows the cost
// of, not what the daemon runs. The plant adds the axes' friction, which the law knows only
// through friction_feedforward.
std::unique_ptr<control::DynamicsModel> make_delta3_model(const config::Config& config, const config::BusConfig& bus) {
  const control::Delta3Robot robot = load_delta3(config, bus);
  return std::make_unique<control::Delta3RigidModel>(robot.geometry, robot.inertia);
}

}  // namespace motion::daemon
