#pragma once

#include <string>

#include "control/models/chain_model.hpp"

namespace motion::control {

/// Throws ModelError unless `model` has the joints of `plant`: the same count and, joint by
/// joint, the same name and type. The message names both sources and the first difference.
/// A controller's model of a machine must at least describe the machine's joints.
void require_same_joints(const ChainModel& plant, const std::string& plant_source, const ChainModel& model,
                         const std::string& model_source);

}  // namespace motion::control
