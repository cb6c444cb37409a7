#pragma once

#include "drivers/canopen/can_frame.hpp"

namespace motion::drivers::canopen {

/// The small contract a CAN transport implements: non-blocking send and receive.
/// Both are RT-safe in every implementation used by the cycle.
class CanPort {
 public:
  virtual ~CanPort() = default;
  /// Queues one frame. False when it could not be queued now (full, bus-off); never blocks.
  virtual bool send(const CanFrame& frame) noexcept = 0;
  /// Takes one received frame, with its RX stamp. False when none is waiting; never blocks.
  virtual bool receive(CanFrame& frame) noexcept = 0;
  /// Waits up to `timeout_ns` for a frame to become readable. Non-RT (set-up and tools only).
  virtual bool wait_readable(rt::Nanos timeout_ns) noexcept = 0;
  /// From here until flush(), send() may only queue frames, to hand them over in one go (one
  /// system call for a cycle's frames where the transport allows it). RT-safe.
  virtual void begin_batch() noexcept {}
  /// Hands over the frames queued since begin_batch(); false if any could not be sent. RT-safe.
  virtual bool flush() noexcept { return true; }
};

}  // namespace motion::drivers::canopen
