#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "control/trajectory/limits.hpp"
#include "daemon/assembly/transports.hpp"
#include "daemon/cycle/motion_cycle.hpp"
#include "rt/cycle_loop.hpp"
#include "rt/rt_setup.hpp"

namespace motion::daemon {

/// Builds the cycle's objects from a validated config: buses with their plants, groups with
/// their laws, everything bound by index. The only code that reads the configuration to decide
/// what to build; the cycle it returns sees plain values only. Set-up only; throws
/// std::runtime_error on what the config loader cannot know (e.g. an unreadable robot file).
std::unique_ptr<MotionCycle> build_motion_cycle(const config::Config& config, const Transports& transports = {});

/// The loop's timing from the config; `duration_s` > 0 asks for a clean stop after that long.
rt::LoopConfig loop_config(const config::Config& config, double duration_s);

rt::RtSettings rt_settings(const config::Config& config);

/// The laws a group is built with, the configured one first: then every other law whose gains
/// the group's config gives (one set per axis) and whose model exists. set-law switches among
/// them by index while the group is disabled.
std::vector<config::LawKind> prepared_laws(const config::Config& config, const config::GroupConfig& group);

/// The axis a group names. Throws std::runtime_error if it is not defined.
const config::AxisConfig& find_axis(const config::Config& config, const std::string& name);

/// Each axis's velocity, acceleration and jerk limits, in group order.
control::JointLimits group_joint_limits(const config::Config& config, const config::GroupConfig& group);

/// Axis names of a group in group order, for reports.
std::vector<std::string> group_axis_names(const config::Config& config, std::size_t group);

}  // namespace motion::daemon
