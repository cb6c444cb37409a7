#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/ethercat/frame.hpp"
#include "rt/time.hpp"

namespace motion::drivers::ethercat {

/// The small contract an EtherCAT transport implements: whole Ethernet frames, non-blocking.
/// send() and receive() are RT-safe in every implementation used by the cycle.
class EcatPort {
 public:
  virtual ~EcatPort() = default;
  /// Sends one frame of `len` bytes. False when it could not be handed over now; never blocks.
  virtual bool send(const std::uint8_t* frame, std::size_t len) noexcept = 0;
  /// Takes one received frame into `buf` (up to `cap` bytes) with its receive time on
  /// CLOCK_MONOTONIC. False when none is waiting; never blocks.
  virtual bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& len, rt::Nanos& rx_ns) noexcept = 0;
  /// Waits up to `timeout_ns` for a frame. Non-RT (set-up and tools only).
  virtual bool wait_readable(rt::Nanos timeout_ns) noexcept = 0;
  /// The source address this port sends with.
  virtual MacAddress mac() const noexcept = 0;
  /// Whether the link is up (carrier). RT-safe; may cost a system call, so the cycle asks only
  /// when frames go missing.
  virtual bool link_up() noexcept { return true; }
  /// When the last frame sent went onto the link, on CLOCK_MONOTONIC, if the transport can tell
  /// (a kernel transmit stamp); false otherwise, and the caller keeps its own stamp. RT-safe.
  virtual bool last_send_ns(rt::Nanos& /*mono_ns*/) noexcept { return false; }
};

}  // namespace motion::drivers::ethercat
