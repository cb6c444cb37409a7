#pragma once

#include <cstdint>

#include "drivers/canopen/can_frame.hpp"

namespace motion::drivers::canopen {

/// What a SocketCAN error frame says about the controller (linux/can/error.h classes).
struct CanErrorInfo {
  bool bus_off = false;
  bool error_passive = false;  ///< RX or TX error counter ≥ 128
  bool warning = false;        ///< an error counter ≥ 96
  bool back_to_active = false; ///< the controller is error active again
  bool restarted = false;      ///< the controller restarted after bus-off
  bool other = false;          ///< protocol, ACK, lost arbitration, bus error, ...
};

/// Decodes an error frame (flags kError). False for a data frame. RT-safe.
bool decode_can_error(const CanFrame& frame, CanErrorInfo& out) noexcept;

/// Builds the error frame a controller would report (for the simulated node and tests). RT-safe.
CanFrame make_can_error(bool bus_off, bool error_passive) noexcept;

}  // namespace motion::drivers::canopen
