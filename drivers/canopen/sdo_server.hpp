#pragma once

#include <cstdint>
#include <vector>

#include "drivers/canopen/can_frame.hpp"

namespace motion::drivers::canopen {

/// What an SDO server reads and writes: the node's object dictionary.
class ObjectAccess {
 public:
  virtual ~ObjectAccess() = default;
  /// Reads index:sub into `out`; returns 0 or an SDO abort code.
  virtual std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) = 0;
  /// Writes index:sub; returns 0 or an SDO abort code.
  virtual std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& in) = 0;
};

/// The server side of one SDO channel (CiA 301), expedited and segmented. Used by the simulated
/// drive node and by unit tests as the client's peer. Not RT-safe.
class SdoServer {
 public:
  SdoServer(std::uint8_t node_id, ObjectAccess& od) noexcept : node_(node_id), od_(od) {}

  /// Feeds a frame; returns true when `out` holds the response. Ignores other COB-IDs.
  bool on_frame(const CanFrame& in, CanFrame& out);

  /// Segments larger than this are refused (abort 0x05040005).
  static constexpr std::size_t kMaxTransfer = 4096;

 private:
  enum class Phase : std::uint8_t { kNone, kUpload, kDownload };
  CanFrame frame() const noexcept;
  void abort(std::uint32_t code, CanFrame& out);

  std::uint8_t node_;
  ObjectAccess& od_;
  Phase phase_ = Phase::kNone;
  std::uint16_t index_ = 0;
  std::uint8_t sub_ = 0;
  bool toggle_ = false;
  std::uint32_t size_ = 0;
  bool size_known_ = false;
  std::size_t offset_ = 0;
  std::vector<std::uint8_t> data_;
};

}  // namespace motion::drivers::canopen
