#include "daemon/assembly/kinematics_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {
namespace {

std::string owner_of(const config::GroupConfig& g, const config::BusConfig& b) {
  return g.model.empty() ? "bus '" + b.name + "': robot" : "group '" + g.name + "': model";
}

std::unique_ptr<control::Kinematics> chain_kinematics(const config::Config& c, const config::GroupConfig& g,
                                                      const config::BusConfig& b, const std::string& file,
                                                      Eigen::Index task_dim = 3) {
  const control::ChainModel chain = load_chain_file(c, file, owner_of(g, b));
  control::SerialKinematicsConfig k;
  k.task_dim = task_dim;
  const auto n = static_cast<Eigen::Index>(g.axes.size());
  k.lower_limit.resize(n);
  k.upper_limit.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const config::AxisConfig& a = find_axis(c, g.axes[static_cast<std::size_t>(i)]);
    k.lower_limit[i] = a.position_min_rad;
    k.upper_limit[i] = a.position_max_rad;
  }
  try {
    return std::make_unique<control::SerialKinematics>(chain, k);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(owner_of(g, b) + " '" + file + "': kinematics: " + e.what());
  }
}

}  // namespace

std::unique_ptr<control::Kinematics> group_kinematics(const config::Config& c, const config::GroupConfig& g) {
  const config::BusConfig* b = group_bus(c, g);
  const std::string file = model_file(c, g);
  if (b == nullptr || file.empty()) return nullptr;
  if (b->plant == config::PlantKind::kDelta3) {
    return std::make_unique<control::Delta3Kinematics>(load_delta3_file(c, file, owner_of(g, *b)).geometry);
  }
  return chain_kinematics(c, g, *b, file);
}

std::unique_ptr<control::Kinematics> task_kinematics(const config::Config& c, const config::GroupConfig& g) {
  const config::BusConfig* b = group_bus(c, g);
  const std::string file = model_file(c, g);
  if (b != nullptr && !file.empty() && b->plant == config::PlantKind::kChain) return chain_kinematics(c, g, *b, file, 6);
  return group_kinematics(c, g);
}

std::unique_ptr<control::Kinematics> plant_tool_kinematics(const config::Config& c, const config::BusConfig& b) {
  switch (b.plant) {
    case config::PlantKind::kDelta3: return std::make_unique<control::Delta3Kinematics>(load_delta3(c, b).geometry);
    case config::PlantKind::kChain: {
      control::SerialKinematicsConfig k;
      k.task_dim = 6;
      try {
        return std::make_unique<control::SerialKinematics>(load_robot(c, b), k);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error("bus '" + b.name + "': robot '" + b.robot + "': kinematics: " + e.what());
      }
    }
    case config::PlantKind::kRigid2Link:
    case config::PlantKind::kFlexible2Link:
    case config::PlantKind::kCompliantGantry: break;  // its contact is the cell's own (compliant_cell_bus)
  }
  return nullptr;
}

std::string no_kinematics_reason(const config::Config& c, const config::GroupConfig& g) {
  if (group_bus(c, g) != nullptr && !model_file(c, g).empty()) return {};
  return "group '" + g.name + "' has no kinematics: only a group whose axes are one bus's, in order, with a robot "
         "file (the bus's plant: delta3 or chain, or the group's model) has a tool point";
}

}  // namespace motion::daemon
