#include "daemon/assembly/kinematics_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/plant_factory.hpp"

namespace motion::daemon {
namespace {

/// The bus that holds exactly the group's axes and names a robot; null if none.
const config::BusConfig* robot_bus(const config::Config& c, const config::GroupConfig& g) {
  for (const auto& b : c.buses) {
    if (b.axes == g.axes && config::plant_has_robot(b.plant)) return &b;
  }
  return nullptr;
}

std::unique_ptr<control::Kinematics> chain_kinematics(const config::Config& c, const config::GroupConfig& g,
                                                      const config::BusConfig& b, Eigen::Index task_dim = 3) {
  const control::ChainModel chain = load_robot(c, b);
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
    throw std::runtime_error("bus '" + b.name + "': robot '" + b.robot + "': kinematics: " + e.what());
  }
}

}  // namespace

std::unique_ptr<control::Kinematics> group_kinematics(const config::Config& c, const config::GroupConfig& g) {
  const config::BusConfig* b = robot_bus(c, g);
  if (b == nullptr) return nullptr;
  switch (b->plant) {
    case config::PlantKind::kDelta3: return std::make_unique<control::Delta3Kinematics>(load_delta3(c, *b).geometry);
    case config::PlantKind::kChain: return chain_kinematics(c, g, *b);
    case config::PlantKind::kRigid2Link:
    case config::PlantKind::kFlexible2Link: break;
  }
  return nullptr;
}

std::unique_ptr<control::Kinematics> task_kinematics(const config::Config& c, const config::GroupConfig& g) {
  const config::BusConfig* b = robot_bus(c, g);
  if (b != nullptr && b->plant == config::PlantKind::kChain) return chain_kinematics(c, g, *b, 6);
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
    case config::PlantKind::kFlexible2Link: break;
  }
  return nullptr;
}

std::string no_kinematics_reason(const config::Config& c, const config::GroupConfig& g) {
  if (robot_bus(c, g) != nullptr) return {};
  return "group '" + g.name + "' has no kinematics: only a group whose axes are one bus's with a robot file "
         "(plant: delta3 or chain), in order, has a tool point";
}

}  // namespace motion::daemon
