#include "daemon/assembly/plant_factory.hpp"

#include <filesystem>
#include <stdexcept>

#include "control/flexible/flexible_plant.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/io/yaml_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/two_link_arm.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/rigid_plant.hpp"

namespace motion::daemon {
namespace {

/// A rigid plant together with the model it integrates (RigidPlant only borrows it).
class ModelPlant final : public control::Plant {
 public:
  ModelPlant(std::unique_ptr<control::DynamicsModel> model, const control::JointFriction& friction)
      : model_(std::move(model)), plant_(*model_, friction) {}
  Eigen::Index dof() const noexcept override { return plant_.dof(); }
  void reset(const control::JointVector& q, const control::JointVector& qd) noexcept override { plant_.reset(q, qd); }
  void step(double dt, const control::JointVector& tau) noexcept override { plant_.step(dt, tau); }
  const control::JointVector& position() const noexcept override { return plant_.position(); }
  const control::JointVector& velocity() const noexcept override { return plant_.velocity(); }
  double energy() noexcept override { return plant_.energy(); }

 private:
  std::unique_ptr<control::DynamicsModel> model_;
  control::RigidPlant plant_;
};

control::ChainModel load_robot(const config::Config& config, const config::BusConfig& bus) {
  const std::string path = resolve_robot_path(config, bus.robot);
  try {
    if (path.ends_with(".urdf") || path.ends_with(".xml")) return control::load_urdf(path);
    return control::load_chain_yaml(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("bus '" + bus.name + "': robot '" + bus.robot + "': " + e.what());
  }
}

}  // namespace

std::string resolve_robot_path(const config::Config& config, const std::string& robot) {
  const std::filesystem::path p(robot);
  if (p.is_absolute() || config.source.empty() || config.source.front() == '<') return robot;
  return (std::filesystem::path(config.source).parent_path() / p).string();
}

std::unique_ptr<control::DynamicsModel> make_model(const config::Config& config, const config::BusConfig& bus) {
  if (bus.plant == "rigid_2link" || bus.plant == "flexible_2link") return std::make_unique<control::TwoLinkArm>();
  if (bus.plant == "chain") {
    auto model = std::make_unique<control::ChainDynamics>(load_robot(config, bus));
    if (static_cast<std::size_t>(model->dof()) != bus.axes.size()) {
      throw std::runtime_error("bus '" + bus.name + "': robot '" + bus.robot + "' has " + std::to_string(model->dof()) +
                               " joints but the bus lists " + std::to_string(bus.axes.size()) + " axes");
    }
    return model;
  }
  throw std::runtime_error("bus '" + bus.name + "': unknown plant '" + bus.plant + "'");
}

std::unique_ptr<control::Plant> make_plant(const config::Config& config, const config::BusConfig& bus,
                                           const control::JointFriction& friction) {
  if (bus.plant == "flexible_2link") {
    control::ElasticArmParams params;
    params.k1 = bus.joint_stiffness_nm_rad;
    params.k2 = bus.joint_stiffness_nm_rad;
    return std::make_unique<control::FlexibleTwoLinkPlant>(params);
  }
  if (bus.plant == "chain") return std::make_unique<control::ChainPlant>(load_robot(config, bus), friction);
  return std::make_unique<ModelPlant>(make_model(config, bus), friction);
}

}  // namespace motion::daemon
