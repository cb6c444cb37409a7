#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace motion::drivers::ethercat {

/// CAN application protocol over EtherCAT (CoE, ETG.1000.6): a 2-byte header after the mailbox
/// header, then, for SDO services, the 8-byte SDO header of CiA 301.
inline constexpr std::size_t kCoeHeaderBytes = 2;
inline constexpr std::size_t kSdoHeaderBytes = 8;  ///< command, index (2), sub-index, data or size (4)

/// CoE services (bits 12–15 of the CoE header).
namespace coe_service {
inline constexpr std::uint8_t kEmergency = 1;
inline constexpr std::uint8_t kSdoRequest = 2;
inline constexpr std::uint8_t kSdoResponse = 3;
inline constexpr std::uint8_t kTxPdo = 4;
inline constexpr std::uint8_t kRxPdo = 5;
inline constexpr std::uint8_t kSdoInformation = 8;
}  // namespace coe_service

constexpr std::uint16_t coe_header(std::uint8_t service, std::uint16_t number = 0) noexcept {
  return static_cast<std::uint16_t>((number & 0x01FF) | (service << 12));
}
constexpr std::uint8_t coe_service_of(std::uint16_t header) noexcept { return static_cast<std::uint8_t>(header >> 12); }

/// SDO command bytes (CiA 301 command specifiers as CoE uses them).
namespace sdo_cmd {
inline constexpr std::uint8_t kDownloadInitiate = 0x20;  ///< ccs 1; | 0x02 expedited, | 0x01 size given, n in bits 2–3
inline constexpr std::uint8_t kDownloadInitiateResponse = 0x60;
inline constexpr std::uint8_t kDownloadSegment = 0x00;   ///< ccs 0; toggle bit 4, n bits 1–3, last bit 0
inline constexpr std::uint8_t kDownloadSegmentResponse = 0x20;  ///< scs 1; toggle bit 4
inline constexpr std::uint8_t kUploadInitiate = 0x40;    ///< ccs 2
inline constexpr std::uint8_t kUploadInitiateResponse = 0x40;  ///< scs 2; | 0x02 expedited, | 0x01 size given
inline constexpr std::uint8_t kUploadSegment = 0x60;     ///< ccs 3; toggle bit 4
inline constexpr std::uint8_t kUploadSegmentResponse = 0x00;  ///< scs 0; toggle bit 4, n bits 1–3, last bit 0
inline constexpr std::uint8_t kAbort = 0x80;
inline constexpr std::uint8_t kToggle = 0x10;
inline constexpr std::uint8_t kExpedited = 0x02;
inline constexpr std::uint8_t kSizeIndicated = 0x01;
inline constexpr std::uint8_t kLastSegment = 0x01;
/// Segment data shorter than 7 bytes says so in bits 1–3 (7 − length); CoE segments may be longer.
inline constexpr std::size_t kMinSegmentData = 7;
}  // namespace sdo_cmd

/// One CoE emergency (service 1): the CiA 301 EMCY payload.
struct CoeEmergency {
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> data{};
  std::array<std::uint8_t, 8> raw{};  ///< the 8 bytes as they arrived
};
/// Decodes a CoE emergency from a mailbox message (`mbx` starts at the mailbox header). False when
/// it is not one or is too short. RT-safe.
bool decode_coe_emergency(const std::uint8_t* mbx, std::size_t len, CoeEmergency& out) noexcept;

}  // namespace motion::drivers::ethercat
