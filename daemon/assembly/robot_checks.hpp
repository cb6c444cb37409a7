#pragma once

#include <vector>

#include "config/loader.hpp"

namespace motion::daemon {

/// The loader's check of every robot file a bus names (`plant: chain` or `plant: delta3`): it
/// loads, and it is of the plant's kind (a delta-3 file for delta3, a URDF or chain file for
/// chain). Reported at the bus's `robot` key, with the robot file's own line and column.
std::vector<config::Finding> check_robot_files(const config::Config& config);

/// The loader's check of a program circle: its group's robot has kinematics, the whole circle
/// is within reach, the joint limits and away from singularities (walked as the cycle will run
/// it, from the joints at its start), and its time law keeps every axis within its velocity
/// and acceleration limits. Reported at `program.circle` (or its time-law key).
std::vector<config::Finding> check_program_circle(const config::Config& config);

}  // namespace motion::daemon
