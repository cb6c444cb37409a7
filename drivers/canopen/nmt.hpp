#pragma once

#include <cstdint>

#include "drivers/canopen/can_frame.hpp"

namespace motion::drivers::canopen {

/// NMT commands (CiA 301), byte 0 of a frame on COB-ID 0.
enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

/// NMT states as a heartbeat reports them.
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

/// The NMT command frame; node 0 addresses every node. RT-safe.
CanFrame make_nmt(NmtCommand command, std::uint8_t node) noexcept;
/// Decodes an NMT command frame; false for anything else (wrong id, length or command). RT-safe.
bool decode_nmt(const CanFrame& frame, NmtCommand& command, std::uint8_t& node) noexcept;

/// A heartbeat (or boot-up, state 0) frame of `node`. RT-safe.
CanFrame make_heartbeat(std::uint8_t node, NmtState state) noexcept;
/// Decodes a heartbeat; false unless the id is 0x701–0x77F, the length 1 and the state known.
/// RT-safe.
bool decode_heartbeat(const CanFrame& frame, std::uint8_t& node, NmtState& state) noexcept;

/// The SYNC frame (no counter). RT-safe.
CanFrame make_sync() noexcept;
bool is_sync(const CanFrame& frame) noexcept;

const char* nmt_state_name(NmtState state) noexcept;

}  // namespace motion::drivers::canopen
