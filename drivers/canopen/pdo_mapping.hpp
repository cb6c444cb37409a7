#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/canopen/can_frame.hpp"
#include "drivers/process_image.hpp"

namespace motion::drivers::canopen {

/// The CiA 402 objects a PDO may carry, with their CANopen data types.
enum class PdoField : std::uint8_t {
  // master → drive (RPDO)
  kControlword,      ///< 6040h UNSIGNED16
  kModeOfOperation,  ///< 6060h INTEGER8
  kTargetPosition,   ///< 607Ah INTEGER32 (counts)
  kTargetVelocity,   ///< 60FFh INTEGER32 (counts/s)
  kTargetTorque,     ///< 6071h INTEGER16 (per-mille of 6076h)
  // drive → master (TPDO)
  kStatusword,       ///< 6041h UNSIGNED16
  kModeDisplay,      ///< 6061h INTEGER8
  kPositionActual,   ///< 6064h INTEGER32
  kVelocityActual,   ///< 606Ch INTEGER32
  kTorqueActual,     ///< 6077h INTEGER16
  kErrorCode,        ///< 603Fh UNSIGNED16
  kTimestamp,        ///< 1013h UNSIGNED32, the node's high-resolution time stamp (µs)
  kFieldCount,
};

struct PdoObject {
  std::uint16_t index;
  std::uint8_t sub;
  std::uint8_t bits;
  bool is_signed;
  bool rx;  ///< may be mapped into an RPDO (else a TPDO)
  PdoField field;
  const char* name;
};

/// The table of mappable objects; nullptr when index:sub is not one of them.
const PdoObject* find_pdo_object(std::uint16_t index, std::uint8_t sub) noexcept;
const PdoObject& pdo_object(PdoField field) noexcept;

/// A mapping entry as written to 1600h/1A00h sub n: index << 16 | sub << 8 | length in bits.
constexpr std::uint32_t encode_mapping(std::uint16_t index, std::uint8_t sub, std::uint8_t bits) noexcept {
  return (static_cast<std::uint32_t>(index) << 16) | (static_cast<std::uint32_t>(sub) << 8) | bits;
}

/// Integer values of every mapped object, as they travel (drive units).
struct RawOutputs {
  std::uint16_t controlword = 0;
  std::int8_t mode = 0;
  std::int32_t target_position = 0;
  std::int32_t target_velocity = 0;
  std::int16_t target_torque = 0;
};
struct RawInputs {
  std::uint16_t statusword = 0;
  std::int8_t mode_display = 0;
  std::int32_t position = 0;
  std::int32_t velocity = 0;
  std::int16_t torque = 0;
  std::uint16_t error_code = 0;
  std::uint32_t timestamp_us = 0;
};

/// One PDO's mapping, compiled at configure time to byte offsets so that the cycle packs and
/// unpacks with no look-ups.
class PdoMap {
 public:
  static constexpr std::size_t kMaxEntries = 8;
  struct Slot {
    PdoField field;
    std::uint8_t offset;  ///< byte offset in the frame
    std::uint8_t bytes;
    bool is_signed;
  };

  PdoMap() = default;
  /// Compiles the (index, sub) list. Throws std::invalid_argument when an object is unknown,
  /// in the wrong direction, repeated, or when the PDO exceeds 8 bytes; `what` names `origin`.
  static PdoMap compile(const std::vector<std::pair<std::uint16_t, std::uint8_t>>& objects, bool rx,
                        const std::string& origin);

  std::uint8_t length() const noexcept { return length_; }
  std::size_t count() const noexcept { return count_; }
  const Slot& slot(std::size_t i) const noexcept { return slots_[i]; }
  bool contains(PdoField f) const noexcept;
  /// 1600h/1A00h sub 1..n values.
  std::vector<std::uint32_t> mapping_entries() const;

  /// Packs an RPDO. RT-safe.
  void pack(const RawOutputs& v, CanFrame& frame) const noexcept;
  /// Unpacks a TPDO; false (and `v` untouched) unless the length matches exactly. RT-safe.
  bool unpack(const CanFrame& frame, RawInputs& v) const noexcept;
  /// As pack/unpack, for inputs/outputs in the other direction (the simulated drive). RT-safe.
  void pack(const RawInputs& v, CanFrame& frame) const noexcept;
  bool unpack(const CanFrame& frame, RawOutputs& v) const noexcept;

 private:
  std::array<Slot, kMaxEntries> slots_{};
  std::uint8_t count_ = 0;
  std::uint8_t length_ = 0;
};

/// Encodes `value` little-endian into `bytes` bytes (two's complement). RT-safe.
void put_integer(std::uint8_t* p, std::int64_t value, int bytes) noexcept;
/// Decodes `bytes` little-endian bytes, sign-extended when `is_signed`. RT-safe.
std::int64_t get_integer(const std::uint8_t* p, int bytes, bool is_signed) noexcept;

/// Checks that an axis's PDOs carry what its mode needs; throws std::invalid_argument naming
/// `origin` and the missing objects. RPDOs: 6040h always, plus 607Ah (CSP), 60FFh (CSV) or
/// 6071h (CST). TPDOs: 6041h and 6064h always, plus 606Ch for CSV and CST (the velocity loop and
/// computed torque need it).
void check_mapping_for_mode(const std::vector<PdoMap>& rpdos, const std::vector<PdoMap>& tpdos,
                            OperatingMode mode, const std::string& origin);

/// One bit per PdoField, for sets of mapped objects.
constexpr std::uint32_t field_bit(PdoField f) noexcept { return 1u << static_cast<unsigned>(f); }
/// The same rule on sets of mapped fields (field_bit masks), whatever carries them (CAN PDOs,
/// EtherCAT PDOs of any length).
void check_fields_for_mode(std::uint32_t rx_fields, std::uint32_t tx_fields, OperatingMode mode,
                           const std::string& origin);

}  // namespace motion::drivers::canopen
