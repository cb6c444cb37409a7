#pragma once

#include <array>
#include <cstdint>

#include "rt/time.hpp"

namespace motion::rt {

enum class Severity : std::uint8_t { kInfo = 0, kWarning = 1, kFault = 2 };

/// Everything the RT side can report. One doc line per value; the non-RT side turns a code into
/// text (see `event_name`).
enum class EventCode : std::uint16_t {
  kStateChange = 1,        ///< group state changed; value = new state, limit = old state
  kDriveFault = 10,        ///< statusword reports Fault / Fault Reaction Active
  kEmergency = 11,         ///< EMCY frame received; raw holds its 8 bytes
  kHeartbeatLost = 12,     ///< consumer heartbeat time elapsed without a heartbeat
  kFeedbackStale = 13,     ///< no fresh feedback for the configured number of cycles
  kFrameError = 14,        ///< malformed frames in a row exceeded the limit
  kBusErrorPassive = 15,   ///< CAN controller error passive
  kBusOff = 16,            ///< CAN controller bus-off: all axes on the bus are lost
  kOverrun = 20,           ///< one cycle ended after the next planned wake; value = overruns in a row,
                           ///< limit = K, raw = how late it ended (int64 ns, see overrun_lateness)
  kOverrunLimit = 21,      ///< K overruns in a row
  kFollowingError = 30,    ///< |q_ref − q| above the limit; value = error, limit = limit
  kNonFinite = 31,         ///< NaN/Inf in feedback or in a controller output
  kPositionLimit = 32,     ///< soft position limit reached
  kVelocityLimit = 33,     ///< soft velocity limit exceeded
  kTorqueSaturated = 34,   ///< a law's torque output was clipped to the limit (warning)
  kCommandDeadline = 40,   ///< a streaming command's deadline passed: ramp to zero
  kQuickStop = 41,         ///< a quick stop (group stop) was commanded
  kEStop = 42,             ///< e-stop input or command
  kCommandRejected = 43,   ///< the cycle refused a command the group's state no longer allows
  kMotionDone = 50,        ///< a move reached its end
  kWorkingCounter = 60,    ///< EtherCAT: a datagram's working counter was not the expected one; value = got, limit = expected
  kFrameLost = 61,         ///< EtherCAT: the cycle's frame did not return; value = lost in a row, limit = the limit
  kSlaveStateChange = 62,  ///< EtherCAT: a slave left OP (or refused a state); value = AL status, limit = AL status code
  kLinkDown = 63,          ///< EtherCAT: the interface lost its carrier
  kDcPhaseError = 64,      ///< EtherCAT: |t_k − SYNC0| above the limit; value = phase error (ns), limit = limit (ns)
};

/// Who raised an event: the loop itself, a bus (axis = index on the bus) or a group (axis =
/// index in the group).
enum class EventSource : std::uint8_t { kLoop = 0, kBus = 1, kGroup = 2 };

/// One event, a plain value that crosses the RT → non-RT queue.
struct Event {
  std::uint64_t sequence = 0;  ///< gap-free per process; a gap on the reader side means drops
  std::uint64_t cycle = 0;     ///< k of the cycle that raised it
  Nanos t_k = 0;
  Severity severity = Severity::kInfo;
  EventCode code = EventCode::kStateChange;
  EventSource source = EventSource::kLoop;
  std::uint8_t source_index = 0;  ///< which bus or group
  std::int16_t axis = -1;      ///< axis index within the source, or -1 for all of it
  double value = 0.0;
  double limit = 0.0;
  std::array<std::uint8_t, 8> raw{};
  std::uint8_t raw_len = 0;
};

/// An overrun's lateness (ns past the wake it had to end by) as the 8 raw bytes of its event,
/// little-endian, and back (0 when the event carries none). RT-safe.
inline std::array<std::uint8_t, 8> lateness_bytes(Nanos late_ns) noexcept {
  std::array<std::uint8_t, 8> b{};
  const auto u = static_cast<std::uint64_t>(late_ns);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(u >> (8 * i));
  return b;
}
inline Nanos overrun_lateness(const Event& e) noexcept {
  if (e.raw_len != 8) return 0;
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < 8; ++i) u |= static_cast<std::uint64_t>(e.raw[i]) << (8 * i);
  return static_cast<Nanos>(u);
}

/// Stable snake_case name of a code, for logs and telemetry.
const char* event_name(EventCode code) noexcept;
const char* severity_name(Severity severity) noexcept;

}  // namespace motion::rt
