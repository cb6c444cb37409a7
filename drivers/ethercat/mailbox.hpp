#pragma once

#include <cstddef>
#include <cstdint>

namespace motion::drivers::ethercat {

/// The mailbox header (ETG.1000.6): 6 bytes in front of every mailbox message in SM0/SM1.
inline constexpr std::size_t kMailboxHeaderBytes = 6;

/// Mailbox types (low nibble of byte 5).
namespace mailbox_type {
inline constexpr std::uint8_t kError = 0x00;
inline constexpr std::uint8_t kAoe = 0x01;
inline constexpr std::uint8_t kEoe = 0x02;
inline constexpr std::uint8_t kCoe = 0x03;
inline constexpr std::uint8_t kFoe = 0x04;
inline constexpr std::uint8_t kSoe = 0x05;
inline constexpr std::uint8_t kVoe = 0x0F;
}  // namespace mailbox_type

struct MailboxHeader {
  std::uint16_t length = 0;   ///< bytes after the header
  std::uint16_t address = 0;  ///< station address of the peer (0: the master)
  std::uint8_t channel = 0;   ///< 6 bits
  std::uint8_t priority = 0;  ///< 2 bits
  std::uint8_t type = 0;      ///< 4 bits, mailbox_type
  std::uint8_t counter = 0;   ///< 3 bits, 1–7 cycling; 0 = not counted
};

/// Writes the header into p[0..5]. RT-safe.
void encode_mailbox_header(const MailboxHeader& h, std::uint8_t* p) noexcept;
/// Reads a header; false unless `len` ≥ 6 and the declared length fits in `len`. RT-safe.
bool decode_mailbox_header(const std::uint8_t* p, std::size_t len, MailboxHeader& h) noexcept;

/// Detail codes of a mailbox error reply (type 0, service 1). One doc line per value.
namespace mailbox_error {
inline constexpr std::uint16_t kSyntax = 0x0001;            ///< syntax of the 6-byte header is wrong
inline constexpr std::uint16_t kUnsupportedProtocol = 0x0002;
inline constexpr std::uint16_t kInvalidChannel = 0x0003;
inline constexpr std::uint16_t kServiceNotSupported = 0x0004;
inline constexpr std::uint16_t kInvalidHeader = 0x0005;
inline constexpr std::uint16_t kSizeTooShort = 0x0006;       ///< received data too short
inline constexpr std::uint16_t kNoMoreMemory = 0x0007;
inline constexpr std::uint16_t kInvalidSize = 0x0008;        ///< length of data inconsistent
}  // namespace mailbox_error
const char* mailbox_error_text(std::uint16_t code) noexcept;

}  // namespace motion::drivers::ethercat
