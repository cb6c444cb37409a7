#include "drivers/canopen/nmt.hpp"

namespace motion::drivers::canopen {

CanFrame make_nmt(NmtCommand command, std::uint8_t node) noexcept {
  CanFrame f;
  f.id = cob::kNmt;
  f.len = 2;
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

bool decode_nmt(const CanFrame& frame, NmtCommand& command, std::uint8_t& node) noexcept {
  if (frame.is_error() || frame.id != cob::kNmt || frame.len != 2 || frame.data[1] > 127) return false;
  switch (frame.data[0]) {
    case 0x01: case 0x02: case 0x80: case 0x81: case 0x82:
      command = static_cast<NmtCommand>(frame.data[0]);
      node = frame.data[1];
      return true;
    default: return false;
  }
}

CanFrame make_heartbeat(std::uint8_t node, NmtState state) noexcept {
  CanFrame f;
  f.id = cob::kHeartbeat + node;
  f.len = 1;
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

bool decode_heartbeat(const CanFrame& frame, std::uint8_t& node, NmtState& state) noexcept {
  if (frame.is_error() || frame.id <= cob::kHeartbeat || frame.id > cob::kHeartbeat + 127 ||
      frame.len != 1) {
    return false;
  }
  switch (frame.data[0] & 0x7F) {  // bit 7 is the legacy node-guarding toggle
    case 0x00: case 0x04: case 0x05: case 0x7F:
      state = static_cast<NmtState>(frame.data[0] & 0x7F);
      node = cob::node_of(frame.id);
      return true;
    default: return false;
  }
}

CanFrame make_sync() noexcept {
  CanFrame f;
  f.id = cob::kSync;
  f.len = 0;
  return f;
}

bool is_sync(const CanFrame& frame) noexcept {
  return !frame.is_error() && frame.id == cob::kSync && frame.len <= 1;
}

const char* nmt_state_name(NmtState state) noexcept {
  switch (state) {
    case NmtState::kBootUp: return "boot-up";
    case NmtState::kStopped: return "stopped";
    case NmtState::kOperational: return "operational";
    case NmtState::kPreOperational: return "pre-operational";
  }
  return "unknown";
}

}  // namespace motion::drivers::canopen
