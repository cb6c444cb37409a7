#pragma once

#include <cstdint>

namespace motion::drivers::ethercat {

/// ESC registers (ETG.1000.4 / ESC datasheets, 0x0000–0x0FFF) that this stack uses.
namespace reg {
inline constexpr std::uint16_t kType = 0x0000;              ///< 8 bit
inline constexpr std::uint16_t kRevision = 0x0001;          ///< 8 bit
inline constexpr std::uint16_t kBuild = 0x0002;             ///< 16 bit
inline constexpr std::uint16_t kFmmuCount = 0x0004;         ///< 8 bit: FMMUs supported
inline constexpr std::uint16_t kSyncManagerCount = 0x0005;  ///< 8 bit: SyncManagers supported
inline constexpr std::uint16_t kRamSize = 0x0006;           ///< 8 bit: process RAM in KiB
inline constexpr std::uint16_t kPortDescriptor = 0x0007;    ///< 8 bit: 2 bits per port
inline constexpr std::uint16_t kFeatures = 0x0008;          ///< 16 bit: ESC features supported
inline constexpr std::uint16_t kStationAddress = 0x0010;    ///< 16 bit: configured station address
inline constexpr std::uint16_t kStationAlias = 0x0012;      ///< 16 bit
inline constexpr std::uint16_t kDlControl = 0x0100;         ///< 32 bit: forwarding, loop control
inline constexpr std::uint16_t kDlStatus = 0x0110;          ///< 16 bit: link and loop state per port
inline constexpr std::uint16_t kAlControl = 0x0120;         ///< 16 bit: requested state, bit 4 = error ack
inline constexpr std::uint16_t kAlStatus = 0x0130;          ///< 16 bit: actual state, bit 4 = error
inline constexpr std::uint16_t kAlStatusCode = 0x0134;      ///< 16 bit
inline constexpr std::uint16_t kPdiControl = 0x0140;        ///< 8 bit
inline constexpr std::uint16_t kEventMask = 0x0200;         ///< 16 bit: ECAT event mask
inline constexpr std::uint16_t kRxErrorCounter = 0x0300;    ///< 8 × 8 bit
inline constexpr std::uint16_t kWatchdogDivider = 0x0400;   ///< 16 bit, in 40 ns units − 2
inline constexpr std::uint16_t kWatchdogProcessData = 0x0420;  ///< 16 bit, in divider units
inline constexpr std::uint16_t kSiiConfig = 0x0500;         ///< 8 bit: bit 0 = EEPROM owned by PDI
inline constexpr std::uint16_t kSiiPdiAccess = 0x0501;      ///< 8 bit
inline constexpr std::uint16_t kSiiControl = 0x0502;        ///< 16 bit: command and status
inline constexpr std::uint16_t kSiiAddress = 0x0504;        ///< 32 bit: word address
inline constexpr std::uint16_t kSiiData = 0x0508;           ///< 32 or 64 bit read data
inline constexpr std::uint16_t kFmmu0 = 0x0600;             ///< 16 bytes per FMMU
inline constexpr std::uint16_t kSyncManager0 = 0x0800;      ///< 8 bytes per SyncManager
inline constexpr std::uint16_t kDcReceiveTime0 = 0x0900;    ///< 4 × 32 bit: port 0–3 receive times (write latches)
inline constexpr std::uint16_t kDcSystemTime = 0x0910;      ///< 64 bit: read = local system time, write = drift compensation input
inline constexpr std::uint16_t kDcReceiveTimeEpu = 0x0918;  ///< 64 bit: local time at the processing unit (latched by 0x0900)
inline constexpr std::uint16_t kDcSystemTimeOffset = 0x0920;  ///< 64 bit: local time + offset = system time
inline constexpr std::uint16_t kDcSystemTimeDelay = 0x0928;   ///< 32 bit: propagation delay from the reference clock
inline constexpr std::uint16_t kDcSystemTimeDifference = 0x092C;  ///< 32 bit: |Δ| with bit 31 = local copy smaller
inline constexpr std::uint16_t kDcSpeedCounterStart = 0x0930;     ///< 16 bit: drift loop bandwidth
inline constexpr std::uint16_t kDcTimeFilterDepth = 0x0934;       ///< 8 bit
inline constexpr std::uint16_t kDcCyclicUnitControl = 0x0980;     ///< 8 bit: 0 = SYNC unit owned by EtherCAT
inline constexpr std::uint16_t kDcActivation = 0x0981;            ///< 8 bit: bit 0 cyclic, bit 1 SYNC0, bit 2 SYNC1
inline constexpr std::uint16_t kDcSyncPulseLength = 0x0982;       ///< 16 bit, 10 ns units
inline constexpr std::uint16_t kDcSync0Status = 0x098E;           ///< 8 bit
inline constexpr std::uint16_t kDcStartTime = 0x0990;             ///< 64 bit: first SYNC0 (write) / next SYNC0 (read)
inline constexpr std::uint16_t kDcSync0CycleTime = 0x09A0;        ///< 32 bit, ns
inline constexpr std::uint16_t kDcSync1CycleTime = 0x09A4;        ///< 32 bit, ns
inline constexpr std::uint16_t kProcessRam = 0x1000;              ///< first byte of process RAM

/// One FMMU's registers (offsets in its 16 bytes).
inline constexpr std::uint16_t fmmu(unsigned n) noexcept { return static_cast<std::uint16_t>(kFmmu0 + 16 * n); }
/// One SyncManager's registers (offsets in its 8 bytes: start 0, length 2, control 4, status 5,
/// activate 6, PDI control 7).
inline constexpr std::uint16_t sync_manager(unsigned n) noexcept {
  return static_cast<std::uint16_t>(kSyncManager0 + 8 * n);
}
}  // namespace reg

/// Bits of the ESC features register (0x0008).
namespace feature {
inline constexpr std::uint16_t kDistributedClocks = 1u << 2;
inline constexpr std::uint16_t kDc64Bit = 1u << 3;
}  // namespace feature

/// SII control/status (0x0502) bits.
namespace sii_control {
inline constexpr std::uint16_t kReadBytes8 = 1u << 6;  ///< read data register holds 8 bytes (else 4)
inline constexpr std::uint16_t kReadCommand = 1u << 8;
inline constexpr std::uint16_t kWriteCommand = 1u << 9;
inline constexpr std::uint16_t kReloadCommand = 1u << 10;
inline constexpr std::uint16_t kChecksumError = 1u << 11;
inline constexpr std::uint16_t kCommandError = 1u << 13;
inline constexpr std::uint16_t kBusy = 1u << 15;
}  // namespace sii_control

/// SyncManager control byte (offset 4): mode bits 0–1 (0 buffered, 2 mailbox), direction bits
/// 2–3 (0 read by the master, 1 written by the master), bit 6 watchdog.
namespace sm_control {
inline constexpr std::uint8_t kMailboxOut = 0x26;  ///< mailbox, master writes, PDI interrupt
inline constexpr std::uint8_t kMailboxIn = 0x22;   ///< mailbox, master reads, PDI interrupt
inline constexpr std::uint8_t kOutputs = 0x64;     ///< buffered, master writes, watchdog on
inline constexpr std::uint8_t kInputs = 0x20;      ///< buffered, master reads
inline constexpr std::uint8_t kDirectionWrite = 0x04;
inline constexpr std::uint8_t kModeMailbox = 0x02;
}  // namespace sm_control
/// SyncManager status byte (offset 5): bit 3 = mailbox full.
inline constexpr std::uint8_t kSmStatusMailboxFull = 0x08;

/// FMMU types (byte 11 of an FMMU): 1 read (slave → master), 2 write (master → slave).
namespace fmmu_type {
inline constexpr std::uint8_t kRead = 1;
inline constexpr std::uint8_t kWrite = 2;
}  // namespace fmmu_type

}  // namespace motion::drivers::ethercat
