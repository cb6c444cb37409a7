#include "drivers/ethercat/frame.hpp"

#include <cstring>

#include "drivers/ethercat/byte_order.hpp"

namespace motion::drivers::ethercat {
namespace {
constexpr std::size_t kPayload = kEthernetHeaderBytes + kFrameHeaderBytes;  // first datagram
constexpr std::uint16_t kLengthMask = 0x07FF;
constexpr std::uint16_t kCirculatingBit = 1u << 14;
constexpr std::uint16_t kMoreBit = 1u << 15;
}  // namespace

void FrameBuilder::begin(const MacAddress& source) noexcept {
  std::memcpy(buf_.data(), kBroadcastMac.data(), 6);
  std::memcpy(buf_.data() + 6, source.data(), 6);
  buf_[12] = static_cast<std::uint8_t>(kEtherType >> 8);  // EtherType is big-endian, as all of Ethernet
  buf_[13] = static_cast<std::uint8_t>(kEtherType & 0xFF);
  size_ = kPayload;
  last_header_ = 0;
  count_ = 0;
}

std::size_t FrameBuilder::room() const noexcept {
  const std::size_t used = size_ + kDatagramOverheadBytes;
  return used >= kMaxFrameBytes ? 0 : kMaxFrameBytes - used;
}

int FrameBuilder::add(Command cmd, std::uint8_t index, std::uint32_t address, std::uint16_t length,
                      const std::uint8_t* data) noexcept {
  if (length > room() || count_ >= ParsedFrame::kMaxDatagrams) return -1;
  if (count_ > 0) {
    std::uint8_t* prev = buf_.data() + last_header_;
    put_u16(prev + 6, static_cast<std::uint16_t>(get_u16(prev + 6) | kMoreBit));
  }
  std::uint8_t* h = buf_.data() + size_;
  h[0] = static_cast<std::uint8_t>(cmd);
  h[1] = index;
  put_u32(h + 2, address);
  put_u16(h + 6, length);
  put_u16(h + 8, 0);
  if (data != nullptr) {
    std::memcpy(h + kDatagramHeaderBytes, data, length);
  } else {
    std::memset(h + kDatagramHeaderBytes, 0, length);
  }
  put_u16(h + kDatagramHeaderBytes + length, 0);  // WKC starts at 0
  last_header_ = size_;
  size_ += kDatagramOverheadBytes + length;
  ++count_;
  return static_cast<int>(last_header_ + kDatagramHeaderBytes);
}

std::size_t FrameBuilder::finish() noexcept {
  const auto ecat_len = static_cast<std::uint16_t>(size_ - kPayload);
  put_u16(buf_.data() + kEthernetHeaderBytes,
          static_cast<std::uint16_t>((ecat_len & kLengthMask) | (kFrameTypeCommands << 12)));
  if (size_ < kMinFrameBytes) {
    std::memset(buf_.data() + size_, 0, kMinFrameBytes - size_);
    size_ = kMinFrameBytes;
  }
  return size_;
}

const char* frame_error_name(FrameError e) noexcept {
  switch (e) {
    case FrameError::kNone: return "none";
    case FrameError::kTooShort: return "too short";
    case FrameError::kForeignEtherType: return "foreign EtherType";
    case FrameError::kNotCommandFrame: return "not an EtherCAT command frame";
    case FrameError::kBadFrameLength: return "bad EtherCAT length";
    case FrameError::kTruncatedDatagram: return "truncated datagram";
    case FrameError::kUnknownCommand: return "unknown command";
    case FrameError::kTooManyDatagrams: return "too many datagrams";
  }
  return "?";
}

std::uint16_t DatagramView::wkc() const noexcept { return get_u16(data + length); }
void DatagramView::set_wkc(std::uint16_t wkc) noexcept { put_u16(data + length, wkc); }
void DatagramView::set_address(std::uint32_t a) noexcept {
  address = a;
  put_u32(header + 2, a);
}

FrameError parse_frame(std::uint8_t* frame, std::size_t len, ParsedFrame& out) noexcept {
  out.count = 0;
  if (frame == nullptr || len < kPayload) return FrameError::kTooShort;
  if ((static_cast<std::uint16_t>(frame[12] << 8) | frame[13]) != kEtherType) return FrameError::kForeignEtherType;
  std::memcpy(out.source.data(), frame + 6, 6);
  const std::uint16_t h = get_u16(frame + kEthernetHeaderBytes);
  if ((h >> 12) != kFrameTypeCommands) return FrameError::kNotCommandFrame;
  const std::size_t ecat_len = h & kLengthMask;
  if (ecat_len > len - kPayload || ecat_len < kDatagramOverheadBytes) return FrameError::kBadFrameLength;
  const std::size_t end = kPayload + ecat_len;
  std::size_t at = kPayload;
  for (;;) {
    if (end - at < kDatagramOverheadBytes) return FrameError::kTruncatedDatagram;
    std::uint8_t* d = frame + at;
    if (d[0] > kLastCommand) return FrameError::kUnknownCommand;
    const std::uint16_t lf = get_u16(d + 6);
    const std::size_t dlen = lf & kLengthMask;
    if (dlen > end - at - kDatagramOverheadBytes) return FrameError::kTruncatedDatagram;
    if (out.count >= ParsedFrame::kMaxDatagrams) return FrameError::kTooManyDatagrams;
    DatagramView& v = out.datagram[out.count++];
    v.cmd = static_cast<Command>(d[0]);
    v.index = d[1];
    v.address = get_u32(d + 2);
    v.length = static_cast<std::uint16_t>(dlen);
    v.circulating = (lf & kCirculatingBit) != 0;
    v.irq = get_u16(d + 8);
    v.header = d;
    v.data = d + kDatagramHeaderBytes;
    at += kDatagramOverheadBytes + dlen;
    if ((lf & kMoreBit) == 0) break;
  }
  // The header's length covers the datagrams exactly; anything after it is Ethernet padding.
  return at == end ? FrameError::kNone : FrameError::kBadFrameLength;
}

}  // namespace motion::drivers::ethercat
