#pragma once

#include <cstddef>

namespace motion::rt {

/// Every fixed capacity of motiond, in one place. The RT side holds fixed arrays of these sizes,
/// so nothing is resized after activation; the config loader refuses, at the offending line, a
/// configuration that needs more. Each layer that keeps its own name for one of them (a process
/// image's axes, a control group's joints, a telemetry sample's axes) defines it from here or
/// static_asserts that it agrees. Plain constants: any layer may include this header, config/
/// too (it is the one header config/ takes from the tree).

/// Axes per bus (the process image), per group (the control laws' fixed-size vectors), and in one
/// configuration. A command's axis mask is one byte, so at most 8.
inline constexpr std::size_t kMaxAxes = 8;

/// Waypoints of the demonstration program (one planned move each).
inline constexpr std::size_t kMaxProgramWaypoints = 64;

/// Waypoints of one trajectory command; the planned path also passes the start, so the path
/// planner holds one more.
inline constexpr std::size_t kMaxCommandWaypoints = 64;
inline constexpr std::size_t kMaxPathPoints = kMaxCommandWaypoints + 1;

/// Commands waiting for the cycle, per producer (the main thread, the DDS command thread).
inline constexpr std::size_t kCommandQueueDepth = 64;
/// Commands the cycle takes from each queue per cycle: the rest wait for the next cycle.
inline constexpr std::size_t kCommandsPerCycle = 16;
/// Cycle samples (one per group per cycle) waiting for the non-RT side: 4 s at 1 kHz.
inline constexpr std::size_t kSampleQueueDepth = 4096;
/// Events waiting for the non-RT side, and the slots of it only faults may take.
inline constexpr std::size_t kEventQueueDepth = 1024;
inline constexpr std::size_t kEventFaultReserve = 64;

static_assert(kMaxAxes <= 8, "GroupCommand::axis_mask is one byte: one bit per axis");
static_assert(kCommandsPerCycle <= kCommandQueueDepth);
static_assert(kEventFaultReserve < kEventQueueDepth);

}  // namespace motion::rt
