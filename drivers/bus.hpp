#pragma once

#include <cstdint>
#include <string>

#include "drivers/process_image.hpp"
#include "rt/bus_diagnostics.hpp"
#include "rt/event.hpp"
#include "rt/event_sink.hpp"
#include "rt/time.hpp"

namespace motion::drivers {

enum class BusStatus : std::uint8_t {
  kOk = 0,        ///< exchange done
  kDegraded = 1,  ///< exchange done, but something was lost (a frame, a sample); see events
  kFault = 2,     ///< the bus cannot be trusted this cycle: stop the group
};

/// Buses report through the cycle's event sink; the drivers name it as their own.
using rt::EventSink;

/// A set of drives that share one transport and one cycle.
/// Lifecycle (non-RT, may throw std::runtime_error with a clear message): the constructor
/// configures from plain parameters → activate() → [cycle: receive(), transmit()]* → deactivate().
class Bus {
 public:
  virtual ~Bus() = default;
  virtual const std::string& name() const noexcept = 0;
  virtual std::size_t axis_count() const noexcept = 0;

  /// Opens the transport and brings the drives to a state where cyclic exchange can start.
  /// Non-RT. Throws on failure (e.g. a node never boots) before anything is enabled.
  virtual void activate() = 0;
  /// Stops cyclic exchange and releases the transport. Non-RT.
  virtual void deactivate() noexcept = 0;

  /// Reads the drives' inputs for cycle t_k into `image.feedback`. RT-safe.
  virtual BusStatus receive(rt::Nanos t_k, ProcessImage& image, EventSink& events) noexcept = 0;
  /// Sends `image.command` to apply at t_k (for CAN: RPDOs, then SYNC). RT-safe.
  virtual BusStatus transmit(rt::Nanos t_k, const ProcessImage& image, EventSink& events) noexcept = 0;
  /// Clears the bus's own latched faults (lost frames, working counters, link), as the operator's
  /// fault reset does; the drives' faults are reset through their controlwords. RT-safe.
  virtual void acknowledge_faults() noexcept {}
  /// Copies the bus's link figures into `out` (lost frames, working counters, slave states, the
  /// DC phase error); a bus that keeps none leaves it as it is (`reported` false). The cycle calls
  /// it on its own thread and hands the copy on. RT-safe: no allocation.
  virtual void fill_diagnostics(rt::BusDiagnostics& /*out*/) const noexcept {}
};

}  // namespace motion::drivers
