#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/canopen/can_port.hpp"

namespace motion::drivers::canopen {

/// An SDO transfer that failed: the node, object and abort reason are in what().
class SdoError : public std::runtime_error {
 public:
  SdoError(const std::string& what, std::uint32_t abort_code)
      : std::runtime_error(what), abort_code_(abort_code) {}
  std::uint32_t abort_code() const noexcept { return abort_code_; }

 private:
  std::uint32_t abort_code_;
};

/// Blocking SDO transfers over a CanPort for set-up code, built on SdoClient. Frames that are not
/// the answer are handed to `other` (heartbeats during configuration, ...). Not RT-safe.
class SdoChannel {
 public:
  SdoChannel(CanPort& port, rt::Nanos timeout_ns) noexcept : port_(port), timeout_ns_(timeout_ns) {}

  std::vector<std::uint8_t> upload(std::uint8_t node, std::uint16_t index, std::uint8_t sub);
  void download(std::uint8_t node, std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& data);
  /// Writes an integer of `bytes` bytes little-endian.
  void write(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes);
  std::uint32_t read_u32(std::uint8_t node, std::uint16_t index, std::uint8_t sub);

  std::function<void(const CanFrame&)> other;

 private:
  CanPort& port_;
  rt::Nanos timeout_ns_;
};

}  // namespace motion::drivers::canopen
