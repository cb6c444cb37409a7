#pragma once

#include <memory>

#include "config/config.hpp"
#include "control/kinematics/kinematics.hpp"

namespace motion::daemon {

/// The kinematics of a group's robot, from the robot file its laws read (group_model.hpp's
/// model_file: the group's `model:`, else its bus's robot), when its axes are exactly one
/// bus's axes, in order: `plant: delta3` gives the delta-3's closed form (control/kinematics/
/// delta3_kinematics.hpp), any other bus a serial chain file's tool point (its last link's frame) as a
/// position task solved by damped least squares within the axes' position limits. Null for every
/// other group (the closed-form 2-link plants name no robot). Each call builds a new instance,
/// one per thread that uses it. Set-up only; throws std::runtime_error naming the file.
std::unique_ptr<control::Kinematics> group_kinematics(const config::Config& config, const config::GroupConfig& group);

/// The kinematics a Cartesian impedance law works in, for the same groups as group_kinematics:
/// the delta-3's closed form (a 3-axis task, the platform does not turn), the chain's last link
/// frame as a 6-axis task (position, then orientation) within the axes' position limits.
std::unique_ptr<control::Kinematics> task_kinematics(const config::Config& config, const config::GroupConfig& group);

/// The true tool kinematics of a simulated bus's robot (chain: the last link's frame, 6 axes;
/// delta3: the platform), for its environment's contact; null for a plant without a robot.
std::unique_ptr<control::Kinematics> plant_tool_kinematics(const config::Config& config, const config::BusConfig& bus);

/// Why a group has no kinematics, for replies; empty when it has.
std::string no_kinematics_reason(const config::Config& config, const config::GroupConfig& group);

}  // namespace motion::daemon
