#pragma once

#include <cstdint>

namespace motion::daemon {

/// Where a group's reference comes from in a cycle: exactly one source at a time.
enum class MotionSource : std::uint8_t {
  kHold = 0,        ///< at rest where it is (or following the measurement while not tracking)
  kProgram = 1,     ///< the demonstration program: a segment to the next waypoint, or its dwell
  kMove = 2,        ///< an operator's move
  kTrajectory = 3,  ///< an operator's timed waypoints
  kJog = 4,         ///< an operator's jog, with its deadman
  kStopRamp = 5,    ///< ramping to standstill with each axis's deceleration limit
  kCartesian = 6,   ///< a Cartesian path (the program's circle, an operator's line) through the IK
  kExcitation = 7,  ///< an excitation command's Fourier series (its move to the start is a kMove)
};

/// Stable snake_case name, for logs.
const char* motion_source_name(MotionSource source) noexcept;

}  // namespace motion::daemon
