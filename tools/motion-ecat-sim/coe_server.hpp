#pragma once

#include <cstdint>
#include <vector>

#include "drivers/canopen/sdo_server.hpp"

namespace motion::ecatsim {

/// The slave's side of CoE SDO (ETG.1000.6): expedited, normal and segmented upload and download
/// against an object dictionary, aborts with the dictionary's codes, and a mailbox error reply for
/// what is not CoE. Not RT-safe (vectors); the simulated slave runs it outside its frame path.
class CoeServer {
 public:
  CoeServer(drivers::canopen::ObjectAccess& od, std::uint16_t mailbox_in_size) noexcept
      : od_(od), in_size_(mailbox_in_size) {}

  /// One message from SM0 (starting at its mailbox header). Returns the reply for SM1, or an empty
  /// vector when there is none.
  std::vector<std::uint8_t> on_message(const std::uint8_t* msg, std::size_t len);

  /// A CoE emergency message (mailbox header included) with `code` and `error_register`.
  static std::vector<std::uint8_t> emergency(std::uint16_t code, std::uint8_t error_register, std::uint8_t counter);

 private:
  std::vector<std::uint8_t> reply(std::uint8_t counter, const std::vector<std::uint8_t>& coe) const;
  std::vector<std::uint8_t> abort(std::uint8_t counter, std::uint16_t index, std::uint8_t sub, std::uint32_t code);
  std::vector<std::uint8_t> sdo(std::uint8_t counter, const std::uint8_t* p, std::size_t n);

  drivers::canopen::ObjectAccess& od_;
  std::uint16_t in_size_;
  enum class Phase : std::uint8_t { kNone, kUpload, kDownload } phase_ = Phase::kNone;
  std::uint16_t index_ = 0;
  std::uint8_t sub_ = 0;
  bool toggle_ = false;
  std::size_t size_ = 0, offset_ = 0;
  std::vector<std::uint8_t> data_;
};

}  // namespace motion::ecatsim
