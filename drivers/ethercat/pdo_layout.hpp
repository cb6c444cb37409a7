#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "drivers/canopen/pdo_mapping.hpp"

namespace motion::drivers::ethercat {

using canopen::PdoField;
using canopen::RawInputs;
using canopen::RawOutputs;

/// One EtherCAT PDO (RxPDO 1600h or TxPDO 1A00h) compiled to byte offsets, from the same table
/// of CiA 402 objects the CAN side maps (drivers/canopen/pdo_mapping.hpp). Unlike a CAN PDO it is
/// not limited to 8 bytes. Pack and unpack use no look-ups: RT-safe.
class PdoLayout {
 public:
  static constexpr std::size_t kMaxEntries = 12;
  struct Slot {
    PdoField field;
    std::uint16_t offset;
    std::uint8_t bytes;
    bool is_signed;
  };

  PdoLayout() = default;
  /// Compiles the (index, sub) list. Throws std::invalid_argument naming `origin` when an object is
  /// unknown, in the wrong direction, repeated, or there are more than kMaxEntries.
  static PdoLayout compile(const std::vector<std::pair<std::uint16_t, std::uint8_t>>& objects, bool rx,
                           const std::string& origin);

  std::uint16_t length() const noexcept { return length_; }
  std::size_t count() const noexcept { return count_; }
  const Slot& slot(std::size_t i) const noexcept { return slots_[i]; }
  bool contains(PdoField f) const noexcept;
  std::uint32_t field_mask() const noexcept;
  /// The mapping entries as written to 1600h/1A00h sub 1..n (index << 16 | sub << 8 | bits).
  std::vector<std::uint32_t> mapping_entries() const;

  /// Master side: outputs into the image, inputs out of it. RT-safe.
  void pack(const RawOutputs& v, std::uint8_t* p) const noexcept;
  void unpack(const std::uint8_t* p, RawInputs& v) const noexcept;
  /// Slave side, the other way round. RT-safe.
  void pack(const RawInputs& v, std::uint8_t* p) const noexcept;
  void unpack(const std::uint8_t* p, RawOutputs& v) const noexcept;

 private:
  std::array<Slot, kMaxEntries> slots_{};
  std::uint8_t count_ = 0;
  std::uint16_t length_ = 0;
};

}  // namespace motion::drivers::ethercat
