#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/ethercat/datagram.hpp"

namespace motion::drivers::ethercat {

using MacAddress = std::array<std::uint8_t, 6>;
inline constexpr MacAddress kBroadcastMac = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

/// Assembles one EtherCAT frame (Ethernet header, EtherCAT header, datagrams) in a fixed buffer.
/// The M ("more datagrams") bits and the header length are set by finish(); frames shorter than
/// the Ethernet minimum are zero-padded. No allocation: RT-safe.
class FrameBuilder {
 public:
  /// Starts a frame from `source` to the broadcast address (EtherCAT slaves accept any).
  void begin(const MacAddress& source) noexcept;
  /// Appends a datagram with `length` data bytes, copied from `data` or zero when null. Returns
  /// the offset of its data in the frame, or −1 when it does not fit (the frame is unchanged).
  int add(Command cmd, std::uint8_t index, std::uint32_t address, std::uint16_t length,
          const std::uint8_t* data = nullptr) noexcept;
  /// Closes the frame; returns its length on the wire (without FCS).
  std::size_t finish() noexcept;

  std::uint8_t* bytes() noexcept { return buf_.data(); }
  const std::uint8_t* bytes() const noexcept { return buf_.data(); }
  std::size_t size() const noexcept { return size_; }
  std::size_t datagram_count() const noexcept { return count_; }
  /// Bytes still free for one more datagram's data (after its header and WKC).
  std::size_t room() const noexcept;

 private:
  std::array<std::uint8_t, kMaxFrameBytes> buf_{};
  std::size_t size_ = 0;
  std::size_t last_header_ = 0;
  std::size_t count_ = 0;
};

/// Why a received frame was dropped. One doc line per value; counted by the master.
enum class FrameError : std::uint8_t {
  kNone = 0,
  kTooShort,           ///< shorter than the Ethernet and EtherCAT headers
  kForeignEtherType,   ///< not 0x88A4
  kNotCommandFrame,    ///< EtherCAT header type is not 1 (commands)
  kBadFrameLength,     ///< the header's length exceeds the frame, or datagrams do not fill it
  kTruncatedDatagram,  ///< a datagram's header, data or WKC runs past the declared length
  kUnknownCommand,     ///< a command code above FRMW
  kTooManyDatagrams,   ///< more datagrams than kMaxDatagrams
};
inline constexpr std::size_t kFrameErrorCount = 8;
const char* frame_error_name(FrameError e) noexcept;

/// One datagram inside a frame, pointing into the frame's buffer.
struct DatagramView {
  Command cmd = Command::kNop;
  std::uint8_t index = 0;
  std::uint32_t address = 0;  ///< ADP | ADO << 16, or the logical address
  std::uint16_t length = 0;
  bool circulating = false;
  std::uint16_t irq = 0;
  std::uint8_t* header = nullptr;  ///< first byte of the datagram header
  std::uint8_t* data = nullptr;    ///< `length` bytes
  std::uint16_t adp() const noexcept { return static_cast<std::uint16_t>(address); }
  std::uint16_t ado() const noexcept { return static_cast<std::uint16_t>(address >> 16); }
  std::uint16_t wkc() const noexcept;
  void set_wkc(std::uint16_t wkc) noexcept;
  /// Rewrites the address field (auto-increment slaves increment ADP as the datagram passes).
  void set_address(std::uint32_t address) noexcept;
};

/// The datagrams of one frame.
struct ParsedFrame {
  static constexpr std::size_t kMaxDatagrams = 64;
  std::size_t count = 0;
  std::array<DatagramView, kMaxDatagrams> datagram{};
  MacAddress source{};
};

/// Checks and splits a frame. Never reads past `len`; on error `out.count` holds the datagrams
/// found before it. The views point into `frame`, so a slave can process them in place. RT-safe.
FrameError parse_frame(std::uint8_t* frame, std::size_t len, ParsedFrame& out) noexcept;

}  // namespace motion::drivers::ethercat
