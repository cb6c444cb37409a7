#pragma once

#include <limits>

#include "drivers/process_image.hpp"

namespace motion::daemon {

/// The drive's torque reading as the cycle's sample carries it (N m at the joint): NaN where the
/// drive reports none, so that a recording never passes a placeholder off as a measurement (the
/// identification reports NaN cycles and leaves them out). RT-safe.
inline double measured_torque(const drivers::AxisFeedback& feedback) noexcept {
  return feedback.torque_reported ? feedback.torque_nm : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace motion::daemon
