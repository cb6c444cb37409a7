#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace motion::drivers::ethercat {

/// The slave information interface (SII EEPROM, ETG.1000.6 / ETG.2010): word addresses of the
/// fixed area and the category types that follow it at word 0x0040.
namespace sii {
inline constexpr std::uint16_t kChecksumWord = 0x0007;  ///< CRC-8 over words 0–6
inline constexpr std::uint16_t kVendorId = 0x0008;      ///< 32 bit
inline constexpr std::uint16_t kProductCode = 0x000A;   ///< 32 bit
inline constexpr std::uint16_t kRevision = 0x000C;      ///< 32 bit
inline constexpr std::uint16_t kSerial = 0x000E;        ///< 32 bit
inline constexpr std::uint16_t kRxMailboxOffset = 0x0018;  ///< standard mailbox, master → slave
inline constexpr std::uint16_t kRxMailboxSize = 0x0019;
inline constexpr std::uint16_t kTxMailboxOffset = 0x001A;  ///< standard mailbox, slave → master
inline constexpr std::uint16_t kTxMailboxSize = 0x001B;
inline constexpr std::uint16_t kMailboxProtocols = 0x001C;  ///< bit 2 = CoE
inline constexpr std::uint16_t kSizeWord = 0x003E;          ///< EEPROM size in KiBit − 1
inline constexpr std::uint16_t kVersionWord = 0x003F;
inline constexpr std::uint16_t kFirstCategory = 0x0040;
inline constexpr std::uint16_t kCategoryStrings = 10;
inline constexpr std::uint16_t kCategoryGeneral = 30;
inline constexpr std::uint16_t kCategoryFmmu = 40;
inline constexpr std::uint16_t kCategorySyncManager = 41;
inline constexpr std::uint16_t kCategoryTxPdo = 50;  ///< inputs (slave → master)
inline constexpr std::uint16_t kCategoryRxPdo = 51;  ///< outputs (master → slave)
inline constexpr std::uint16_t kCategoryDc = 60;
inline constexpr std::uint16_t kCategoryEnd = 0xFFFF;
inline constexpr std::uint16_t kMailboxCoe = 1u << 2;
}  // namespace sii

/// CRC-8 of the SII's first 14 bytes (polynomial x⁸ + x² + x + 1, initial value 0xFF). Pure.
std::uint8_t sii_crc8(const std::uint8_t* bytes, std::size_t len) noexcept;

struct SiiPdoEntry {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint8_t bits = 0;
};
struct SiiPdo {
  std::uint16_t index = 0;   ///< 16xxh (RxPDO) or 1Axxh (TxPDO)
  std::uint8_t sync_manager = 0;
  std::vector<SiiPdoEntry> entries;
};
struct SiiSyncManager {
  std::uint16_t start = 0;
  std::uint16_t length = 0;
  std::uint8_t control = 0;
  std::uint8_t enable = 0;
  std::uint8_t type = 0;  ///< 1 mailbox out, 2 mailbox in, 3 outputs, 4 inputs
};

/// What the master needs from a slave's SII.
struct SiiInfo {
  std::uint32_t vendor_id = 0, product_code = 0, revision = 0, serial = 0;
  std::uint16_t rx_mailbox_offset = 0, rx_mailbox_size = 0;
  std::uint16_t tx_mailbox_offset = 0, tx_mailbox_size = 0;
  std::uint16_t mailbox_protocols = 0;
  bool checksum_ok = false;
  std::string name;  ///< from the general category's name index, if any
  std::vector<SiiSyncManager> sync_managers;
  std::vector<std::uint8_t> fmmu_usage;  ///< 1 outputs, 2 inputs, 3 SM status
  std::vector<SiiPdo> rx_pdos, tx_pdos;  ///< the default PDOs
};

/// Parses an SII image of `words` (the whole EEPROM, or as much of it as was read). Categories
/// that run past the end are ignored, never read past it. Throws std::invalid_argument when the
/// fixed area (64 words) is missing. Non-RT.
SiiInfo parse_sii(const std::vector<std::uint16_t>& words);

/// Where the category list ends (word address of the end marker or of the end of `words`), so a
/// master that reads the EEPROM in pieces knows when to stop. Pure.
std::size_t sii_category_end(const std::vector<std::uint16_t>& words) noexcept;

}  // namespace motion::drivers::ethercat
