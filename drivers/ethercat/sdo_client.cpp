#include "drivers/ethercat/sdo_client.hpp"

#include <cstdio>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/coe.hpp"
#include "drivers/ethercat/coe_abort.hpp"

namespace motion::drivers::ethercat {
namespace {

constexpr std::size_t kSdoAt = kMailboxHeaderBytes + kCoeHeaderBytes;  // SDO header in a reply

std::vector<std::uint8_t> sdo_request(std::uint8_t cmd, std::uint16_t index, std::uint8_t sub) {
  std::vector<std::uint8_t> r(kCoeHeaderBytes + kSdoHeaderBytes, 0);
  put_u16(r.data(), coe_header(coe_service::kSdoRequest));
  r[2] = cmd;
  put_u16(r.data() + 3, index);
  r[5] = sub;
  return r;
}

}  // namespace

std::string CoeSdoClient::where(std::uint16_t index, std::uint8_t sub) const {
  char b[64];
  std::snprintf(b, sizeof b, "SDO %04Xh:%02Xh of slave 0x%04X", index, sub, mbx_.station());
  return b;
}

std::vector<std::uint8_t> CoeSdoClient::exchange(const std::vector<std::uint8_t>& request, std::uint16_t index,
                                                 std::uint8_t sub) {
  mbx_.send(mailbox_type::kCoe, request);
  std::vector<std::uint8_t> reply = mbx_.receive();
  MailboxHeader h;
  decode_mailbox_header(reply.data(), reply.size(), h);
  if (h.type != mailbox_type::kCoe || h.length < kCoeHeaderBytes + 1) {
    throw CoeSdoError(where(index, sub) + ": reply is not CoE", 0);
  }
  const std::uint8_t service = coe_service_of(get_u16(reply.data() + kMailboxHeaderBytes));
  if (service != coe_service::kSdoResponse && service != coe_service::kSdoRequest) {
    throw CoeSdoError(where(index, sub) + ": reply is CoE service " + std::to_string(service) + ", not an SDO response", 0);
  }
  if (reply[kSdoAt] == sdo_cmd::kAbort) {
    const std::uint32_t code = reply.size() >= kSdoAt + 8 ? get_u32(reply.data() + kSdoAt + 4) : 0;
    char b[16];
    std::snprintf(b, sizeof b, "0x%08X", code);
    throw CoeSdoError(where(index, sub) + ": aborted with " + b + " (" + coe_abort_text(code) + ")", code);
  }
  return reply;
}

void CoeSdoClient::download(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& data) {
  if (data.size() <= 4) {
    // Expedited: n = number of unused bytes of the 4 data bytes.
    const auto n = static_cast<std::uint8_t>(4 - data.size());
    auto req = sdo_request(static_cast<std::uint8_t>(sdo_cmd::kDownloadInitiate | sdo_cmd::kExpedited |
                                                     sdo_cmd::kSizeIndicated | (n << 2)),
                           index, sub);
    std::copy(data.begin(), data.end(), req.begin() + kCoeHeaderBytes + 4);
    const auto reply = exchange(req, index, sub);
    if (reply[kSdoAt] != sdo_cmd::kDownloadInitiateResponse) {
      throw CoeSdoError(where(index, sub) + ": unexpected download response", 0);
    }
    return;
  }
  // Normal: the complete size, then as much data as the mailbox takes; segments for the rest.
  const std::size_t room = mbx_.layout().out_size - kMailboxHeaderBytes - kCoeHeaderBytes - kSdoHeaderBytes;
  auto req = sdo_request(sdo_cmd::kDownloadInitiate | sdo_cmd::kSizeIndicated, index, sub);
  put_u32(req.data() + kCoeHeaderBytes + 4, static_cast<std::uint32_t>(data.size()));
  const std::size_t first = std::min(room, data.size());
  req.insert(req.end(), data.begin(), data.begin() + static_cast<long>(first));
  auto reply = exchange(req, index, sub);
  if (reply[kSdoAt] != sdo_cmd::kDownloadInitiateResponse) throw CoeSdoError(where(index, sub) + ": unexpected download response", 0);
  std::size_t at = first;
  bool toggle = false;
  const std::size_t seg_room = mbx_.layout().out_size - kMailboxHeaderBytes - kCoeHeaderBytes - 1;
  while (at < data.size()) {
    const std::size_t n = std::min(seg_room, data.size() - at);
    const bool last = at + n == data.size();
    std::vector<std::uint8_t> seg(kCoeHeaderBytes + 1, 0);
    put_u16(seg.data(), coe_header(coe_service::kSdoRequest));
    auto cmd = static_cast<std::uint8_t>(sdo_cmd::kDownloadSegment | (toggle ? sdo_cmd::kToggle : 0) | (last ? sdo_cmd::kLastSegment : 0));
    if (n < sdo_cmd::kMinSegmentData) cmd = static_cast<std::uint8_t>(cmd | ((sdo_cmd::kMinSegmentData - n) << 1));
    seg[2] = cmd;
    seg.insert(seg.end(), data.begin() + static_cast<long>(at), data.begin() + static_cast<long>(at + n));
    seg.resize(std::max(seg.size(), kCoeHeaderBytes + 1 + sdo_cmd::kMinSegmentData), 0);
    reply = exchange(seg, index, sub);
    ++segments_;
    const std::uint8_t expect = sdo_cmd::kDownloadSegmentResponse | (toggle ? sdo_cmd::kToggle : 0);
    if (reply[kSdoAt] != expect) throw CoeSdoError(where(index, sub) + ": segment response out of step (toggle)", 0);
    toggle = !toggle;
    at += n;
  }
}

std::vector<std::uint8_t> CoeSdoClient::upload(std::uint16_t index, std::uint8_t sub) {
  auto reply = exchange(sdo_request(sdo_cmd::kUploadInitiate, index, sub), index, sub);
  const std::uint8_t cmd = reply[kSdoAt];
  if ((cmd & 0xE0) != sdo_cmd::kUploadInitiateResponse) throw CoeSdoError(where(index, sub) + ": unexpected upload response", 0);
  if ((cmd & sdo_cmd::kExpedited) != 0) {
    const std::size_t n = (cmd & sdo_cmd::kSizeIndicated) != 0 ? 4 - ((cmd >> 2) & 0x03) : 4;
    return {reply.begin() + kSdoAt + 4, reply.begin() + static_cast<long>(kSdoAt + 4 + n)};
  }
  const std::uint32_t size = get_u32(reply.data() + kSdoAt + 4);
  std::vector<std::uint8_t> out(reply.begin() + kSdoAt + kSdoHeaderBytes, reply.end());
  if (out.size() >= size) {
    out.resize(size);
    return out;
  }
  bool toggle = false;
  while (out.size() < size) {
    std::vector<std::uint8_t> req(kCoeHeaderBytes + kSdoHeaderBytes, 0);
    put_u16(req.data(), coe_header(coe_service::kSdoRequest));
    req[2] = sdo_cmd::kUploadSegment | (toggle ? sdo_cmd::kToggle : 0);
    reply = exchange(req, index, sub);
    ++segments_;
    const std::uint8_t c = reply[kSdoAt];
    if ((c & 0xE0) != sdo_cmd::kUploadSegmentResponse || ((c & sdo_cmd::kToggle) != 0) != toggle) {
      throw CoeSdoError(where(index, sub) + ": segment out of step (toggle)", 0);
    }
    MailboxHeader h;
    decode_mailbox_header(reply.data(), reply.size(), h);
    std::size_t n = h.length - kCoeHeaderBytes - 1;
    if (n <= sdo_cmd::kMinSegmentData) n = sdo_cmd::kMinSegmentData - ((c >> 1) & 0x07);
    n = std::min(n, static_cast<std::size_t>(size) - out.size());
    out.insert(out.end(), reply.begin() + kSdoAt + 1, reply.begin() + static_cast<long>(kSdoAt + 1 + n));
    toggle = !toggle;
    if ((c & sdo_cmd::kLastSegment) != 0) break;
  }
  if (out.size() != size) throw CoeSdoError(where(index, sub) + ": segmented upload ended at " + std::to_string(out.size()) + " of " + std::to_string(size) + " bytes", 0);
  return out;
}

void CoeSdoClient::write(std::uint16_t index, std::uint8_t sub, std::uint64_t value, std::size_t bytes) {
  std::vector<std::uint8_t> d(bytes);
  for (std::size_t i = 0; i < bytes; ++i) d[i] = static_cast<std::uint8_t>(value >> (8 * i));
  download(index, sub, d);
}

std::uint64_t CoeSdoClient::read(std::uint16_t index, std::uint8_t sub) {
  const auto d = upload(index, sub);
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < d.size() && i < 8; ++i) v |= static_cast<std::uint64_t>(d[i]) << (8 * i);
  return v;
}

}  // namespace motion::drivers::ethercat
