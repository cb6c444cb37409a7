#pragma once

#include <cstddef>
#include <cstdint>

namespace motion::drivers::ethercat {

/// EtherType of EtherCAT frames (ETG.1000.4).
inline constexpr std::uint16_t kEtherType = 0x88A4;

/// Datagram commands (ETG.1000.4, table "EtherCAT command types").
enum class Command : std::uint8_t {
  kNop = 0,    ///< no operation
  kAprd = 1,   ///< auto-increment physical read
  kApwr = 2,   ///< auto-increment physical write
  kAprw = 3,   ///< auto-increment physical read-write
  kFprd = 4,   ///< configured-address physical read
  kFpwr = 5,   ///< configured-address physical write
  kFprw = 6,   ///< configured-address physical read-write
  kBrd = 7,    ///< broadcast read (every slave ORs its data in)
  kBwr = 8,    ///< broadcast write
  kBrw = 9,    ///< broadcast read-write
  kLrd = 10,   ///< logical read (through the FMMUs)
  kLwr = 11,   ///< logical write
  kLrw = 12,   ///< logical read-write
  kArmw = 13,  ///< auto-increment read, multiple write (the addressed slave reads, all others write)
  kFrmw = 14,  ///< configured-address read, multiple write
};
inline constexpr std::uint8_t kLastCommand = 14;

/// "APRD", "LRW", ...; "?" for a value outside the table. RT-safe.
const char* command_name(Command cmd) noexcept;

/// Sizes of the frame parts, in bytes.
inline constexpr std::size_t kEthernetHeaderBytes = 14;  ///< destination, source, EtherType
inline constexpr std::size_t kFrameHeaderBytes = 2;      ///< EtherCAT header: length (11 bits), type (4 bits)
inline constexpr std::size_t kDatagramHeaderBytes = 10;  ///< cmd, idx, address (4), length/flags (2), IRQ (2)
inline constexpr std::size_t kWkcBytes = 2;
inline constexpr std::size_t kDatagramOverheadBytes = kDatagramHeaderBytes + kWkcBytes;
inline constexpr std::size_t kMaxFrameBytes = 1514;     ///< without the FCS
inline constexpr std::size_t kMinFrameBytes = 60;       ///< Ethernet minimum without the FCS (padded)
inline constexpr std::size_t kMaxDatagramData = kMaxFrameBytes - kEthernetHeaderBytes - kFrameHeaderBytes -
                                                kDatagramOverheadBytes;
/// Header type of EtherCAT command frames (the only kind this stack speaks).
inline constexpr std::uint8_t kFrameTypeCommands = 1;

/// The 32-bit address field: ADP (position or station address) and ADO (register offset) for
/// the physical commands, one logical address for LRD/LWR/LRW.
constexpr std::uint32_t physical_address(std::uint16_t adp, std::uint16_t ado) noexcept {
  return static_cast<std::uint32_t>(adp) | (static_cast<std::uint32_t>(ado) << 16);
}
/// ADP of the slave at auto-increment `position` (0, 1, ...): each slave increments ADP and the
/// one that sees 0 is addressed, so the master sends −position.
constexpr std::uint16_t auto_increment_adp(std::uint16_t position) noexcept {
  return static_cast<std::uint16_t>(0x10000u - position);
}

/// The working-counter increment of one slave that executes `cmd` successfully, ETG.1000.4:
/// read +1, write +1, read-write +3 (+1 read, +2 write). For LRW the slave adds +1 if it read
/// and +2 if it wrote through its FMMUs. RT-safe.
constexpr std::uint16_t wkc_read = 1;
constexpr std::uint16_t wkc_write = 1;
constexpr std::uint16_t wkc_read_write = 3;

}  // namespace motion::drivers::ethercat
