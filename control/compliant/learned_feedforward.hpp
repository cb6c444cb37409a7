#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/compliant/preview_filter.hpp"
#include "control/compliant/tool_inertia.hpp"

namespace motion::control {

/// The robot name the study learns for and a daemon's compliant-gantry bus expects.
inline constexpr const char* kCompliantGantryRobot = "gantry_xyz";
/// The robot name the study on the 6-axis chain learns for (no daemon bus carries it yet).
inline constexpr const char* kCompliantChainRobot = "ur5_compliant";

/// What the compliant-sensor study learns for one robot at one command period, and what a
/// group applies: the robot level's preview filter (q_d → q_c, eq. 5), the end-effector level's
/// regressed filter (x_t → x_d, eq. 10), the tool's identified inertia and the sensor
/// compliance the force law was tuned with. Only valid for the robot (name and axes, in order)
/// and period it was learned on.
struct LearnedFeedforward {
  std::string robot;
  std::vector<std::string> axes;
  std::int64_t period_ns = 0;
  PreviewFilter robot_level;
  PreviewFilter end_effector;
  ToolInertia tool;
  Vec3 sensor_compliance_m_n = Vec3::Zero();
};

}  // namespace motion::control
