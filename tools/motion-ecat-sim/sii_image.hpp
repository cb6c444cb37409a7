#pragma once

#include <cstdint>
#include <vector>

namespace motion::ecatsim {

/// The identity a simulated slave reports in its SII.
struct SlaveIdentity {
  std::uint32_t vendor_id = 0x00000C0D;
  std::uint32_t product_code = 0x00000402;
  std::uint32_t revision = 0x00010000;
  std::uint32_t serial = 0;
};

/// Where the simulated ESC keeps its mailboxes and process data.
inline constexpr std::uint16_t kMailboxOutStart = 0x1000;
inline constexpr std::uint16_t kMailboxInStart = 0x1080;
inline constexpr std::uint16_t kMailboxSize = 128;
inline constexpr std::uint16_t kOutputsStart = 0x1100;
inline constexpr std::uint16_t kInputsStart = 0x1180;

/// The SII EEPROM image of a CiA 402 drive (ETG.2010 layout): the fixed area with identity and
/// mailbox settings and its CRC, then the strings, general, FMMU, SyncManager, TxPDO and RxPDO
/// categories (the default PDOs of CSP) and the end marker.
std::vector<std::uint16_t> build_sii_image(const SlaveIdentity& id);

}  // namespace motion::ecatsim
