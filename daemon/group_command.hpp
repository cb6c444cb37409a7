#pragma once

#include <array>
#include <cstdint>

#include "drivers/process_image.hpp"

namespace motion::daemon {

/// A command for one group, already validated on the non-RT side, as it crosses the command
/// ring into the cycle. A plain value; the cycle re-checks only what can change in between
/// (the group's state).
struct GroupCommand {
  enum class Type : std::uint8_t {
    kEnable,
    kDisable,
    kQuickStop,
    kFaultReset,
    kMove,      ///< quintic to `target_rad` in `duration_s` from rest
    kShutdown,  ///< clean exit: stop, ramp torque to zero, disable, finish
    kEStop,     ///< like quick stop, then latched as a fault
  };
  Type type = Type::kDisable;
  std::uint8_t group = 0;
  std::uint64_t sequence = 0;
  std::array<double, drivers::kMaxAxes> target_rad{};
  double duration_s = 0.0;
};

}  // namespace motion::daemon
