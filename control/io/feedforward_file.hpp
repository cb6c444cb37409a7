#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/compliant/learned_feedforward.hpp"

namespace motion::control {

/// What a group expects of a learned feedforward file: the robot it drives and its period.
struct FeedforwardExpectation {
  std::string robot;
  std::vector<std::string> axes;  ///< in process-image order
  std::int64_t period_ns = 0;
};

/// Writes the learned feedforward as YAML:
///   format: motiond-learned-feedforward
///   version: 1
///   robot: gantry_xyz
///   axes: [x, y, z]
///   period_ns: 4000000
///   sensor_compliance_m_n: [cx, cy, cz]
///   tool: {span: 5, rest: [6 numbers], acceleration_gain: [6 rows of 3]}
///   robot_level: {past: 0, future: 30, gain: [K_1 … K_30, each p rows of p, p the axes]}
///   end_effector: {past: n1, future: n2, gain: [K_−n1 … K_−1, K_1 … K_n2, each 3×3]}
/// Numbers carry 17 significant digits, so a load gives back the same doubles. Throws
/// ModelError naming the file when it cannot be written.
void save_feedforward(const std::string& path, const LearnedFeedforward& feedforward);

/// Reads a file written by save_feedforward() and refuses it — ModelError with
/// file:line:column and the reason — when it is malformed, when a filter's shape does not
/// match the axis count, when a number is not finite, or when it was learned for another robot
/// (name or axes, in order) or another period than `expected`.
LearnedFeedforward load_feedforward(const std::string& path, const FeedforwardExpectation& expected);

/// As load_feedforward() from a string; `source` names it in errors.
LearnedFeedforward load_feedforward_string(const std::string& text, const std::string& source,
                                           const FeedforwardExpectation& expected);

}  // namespace motion::control
