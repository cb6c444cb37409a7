#include "tools/motion-ecat-sim/coe_server.hpp"

#include <algorithm>

#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/coe.hpp"
#include "drivers/ethercat/mailbox.hpp"

namespace motion::ecatsim {

using namespace drivers::ethercat;
namespace sdo_abort = drivers::canopen::sdo_abort;

std::vector<std::uint8_t> CoeServer::reply(std::uint8_t counter, const std::vector<std::uint8_t>& coe) const {
  std::vector<std::uint8_t> m(kMailboxHeaderBytes + coe.size());
  MailboxHeader h;
  h.length = static_cast<std::uint16_t>(coe.size());
  h.type = mailbox_type::kCoe;
  h.counter = counter;
  encode_mailbox_header(h, m.data());
  std::copy(coe.begin(), coe.end(), m.begin() + kMailboxHeaderBytes);
  return m;
}

std::vector<std::uint8_t> CoeServer::emergency(std::uint16_t code, std::uint8_t error_register, std::uint8_t counter) {
  std::vector<std::uint8_t> m(kMailboxHeaderBytes + kCoeHeaderBytes + 8, 0);
  MailboxHeader h;
  h.length = kCoeHeaderBytes + 8;
  h.type = mailbox_type::kCoe;
  h.counter = counter;
  encode_mailbox_header(h, m.data());
  put_u16(m.data() + kMailboxHeaderBytes, coe_header(coe_service::kEmergency));
  put_u16(m.data() + kMailboxHeaderBytes + 2, code);
  m[kMailboxHeaderBytes + 4] = error_register;
  return m;
}

std::vector<std::uint8_t> CoeServer::abort(std::uint8_t counter, std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
  phase_ = Phase::kNone;
  std::vector<std::uint8_t> c(kCoeHeaderBytes + kSdoHeaderBytes, 0);
  put_u16(c.data(), coe_header(coe_service::kSdoRequest));  // aborts travel as SDO requests
  c[2] = sdo_cmd::kAbort;
  put_u16(c.data() + 3, index);
  c[5] = sub;
  put_u32(c.data() + 6, code);
  return reply(counter, c);
}

std::vector<std::uint8_t> CoeServer::on_message(const std::uint8_t* msg, std::size_t len) {
  MailboxHeader h;
  if (!decode_mailbox_header(msg, len, h) || h.length < kCoeHeaderBytes) {
    std::vector<std::uint8_t> e(kMailboxHeaderBytes + 4, 0);
    MailboxHeader eh;
    eh.length = 4;
    eh.type = mailbox_type::kError;
    encode_mailbox_header(eh, e.data());
    put_u16(e.data() + kMailboxHeaderBytes, 0x0001);
    put_u16(e.data() + kMailboxHeaderBytes + 2, mailbox_error::kSizeTooShort);
    return e;
  }
  if (h.type != mailbox_type::kCoe) {
    std::vector<std::uint8_t> e(kMailboxHeaderBytes + 4, 0);
    MailboxHeader eh;
    eh.length = 4;
    eh.type = mailbox_type::kError;
    encode_mailbox_header(eh, e.data());
    put_u16(e.data() + kMailboxHeaderBytes, 0x0001);
    put_u16(e.data() + kMailboxHeaderBytes + 2, mailbox_error::kUnsupportedProtocol);
    return e;
  }
  const std::uint8_t* p = msg + kMailboxHeaderBytes;
  if (coe_service_of(get_u16(p)) != coe_service::kSdoRequest || h.length < kCoeHeaderBytes + 1) return {};
  return sdo(h.counter, p + kCoeHeaderBytes, h.length - kCoeHeaderBytes);
}

std::vector<std::uint8_t> CoeServer::sdo(std::uint8_t counter, const std::uint8_t* p, std::size_t n) {
  const std::uint8_t cmd = p[0];
  const std::uint8_t ccs = cmd & 0xE0;
  const bool initiate = ccs == sdo_cmd::kDownloadInitiate || ccs == sdo_cmd::kUploadInitiate;
  if (initiate && n < kSdoHeaderBytes) return abort(counter, 0, 0, sdo_abort::kBadCommand);
  const std::uint16_t index = initiate ? get_u16(p + 1) : index_;
  const std::uint8_t sub = initiate ? p[3] : sub_;
  std::vector<std::uint8_t> c(kCoeHeaderBytes + kSdoHeaderBytes, 0);
  put_u16(c.data(), coe_header(coe_service::kSdoResponse));
  put_u16(c.data() + 3, index);
  c[5] = sub;
  // Room for data in one reply to SM1.
  const std::size_t room = in_size_ - kMailboxHeaderBytes - kCoeHeaderBytes;
  switch (ccs) {
    case sdo_cmd::kDownloadInitiate: {
      if ((cmd & sdo_cmd::kExpedited) != 0) {
        const std::size_t len = (cmd & sdo_cmd::kSizeIndicated) != 0 ? 4 - ((cmd >> 2) & 0x03) : 4;
        const std::uint32_t code = od_.write(index, sub, std::vector<std::uint8_t>(p + 4, p + 4 + len));
        if (code != 0) return abort(counter, index, sub, code);
        c[2] = sdo_cmd::kDownloadInitiateResponse;
        return reply(counter, c);
      }
      size_ = get_u32(p + 4);
      if (size_ > 4096) return abort(counter, index, sub, sdo_abort::kOutOfMemory);
      data_.assign(p + kSdoHeaderBytes, p + std::min(n, kSdoHeaderBytes + size_));
      index_ = index;
      sub_ = sub;
      toggle_ = false;
      c[2] = sdo_cmd::kDownloadInitiateResponse;
      if (data_.size() >= size_) {
        phase_ = Phase::kNone;
        const std::uint32_t code = od_.write(index, sub, data_);
        if (code != 0) return abort(counter, index, sub, code);
      } else {
        phase_ = Phase::kDownload;
      }
      return reply(counter, c);
    }
    case sdo_cmd::kDownloadSegment: {
      if (phase_ != Phase::kDownload) return abort(counter, index, sub, sdo_abort::kBadCommand);
      if (((cmd & sdo_cmd::kToggle) != 0) != toggle_) return abort(counter, index, sub, sdo_abort::kToggleBit);
      std::size_t len = n - 1;
      if (len <= sdo_cmd::kMinSegmentData) len = sdo_cmd::kMinSegmentData - ((cmd >> 1) & 0x07);
      len = std::min(len, size_ - data_.size());
      data_.insert(data_.end(), p + 1, p + 1 + len);
      c.resize(kCoeHeaderBytes + kSdoHeaderBytes);
      c[2] = static_cast<std::uint8_t>(sdo_cmd::kDownloadSegmentResponse | (toggle_ ? sdo_cmd::kToggle : 0));
      toggle_ = !toggle_;
      if ((cmd & sdo_cmd::kLastSegment) != 0) {
        phase_ = Phase::kNone;
        if (data_.size() != size_) return abort(counter, index, sub, sdo_abort::kLengthMismatch);
        const std::uint32_t code = od_.write(index_, sub_, data_);
        if (code != 0) return abort(counter, index, sub, code);
      }
      return reply(counter, c);
    }
    case sdo_cmd::kUploadInitiate: {
      std::vector<std::uint8_t> v;
      const std::uint32_t code = od_.read(index, sub, v);
      if (code != 0) return abort(counter, index, sub, code);
      if (v.size() <= 4) {
        c[2] = static_cast<std::uint8_t>(sdo_cmd::kUploadInitiateResponse | sdo_cmd::kExpedited | sdo_cmd::kSizeIndicated |
                                         ((4 - v.size()) << 2));
        std::copy(v.begin(), v.end(), c.begin() + 6);
        return reply(counter, c);
      }
      c[2] = sdo_cmd::kUploadInitiateResponse | sdo_cmd::kSizeIndicated;
      put_u32(c.data() + 6, static_cast<std::uint32_t>(v.size()));
      const std::size_t first = std::min(v.size(), room - kSdoHeaderBytes);
      c.insert(c.end(), v.begin(), v.begin() + static_cast<long>(first));
      if (first < v.size()) {
        phase_ = Phase::kUpload;
        data_ = std::move(v);
        offset_ = first;
        index_ = index;
        sub_ = sub;
        toggle_ = false;
      }
      return reply(counter, c);
    }
    case sdo_cmd::kUploadSegment: {
      if (phase_ != Phase::kUpload) return abort(counter, index, sub, sdo_abort::kBadCommand);
      if (((cmd & sdo_cmd::kToggle) != 0) != toggle_) return abort(counter, index, sub, sdo_abort::kToggleBit);
      const std::size_t len = std::min(data_.size() - offset_, room - 1);
      const bool last = offset_ + len == data_.size();
      std::vector<std::uint8_t> s(kCoeHeaderBytes + 1, 0);
      put_u16(s.data(), coe_header(coe_service::kSdoResponse));
      std::uint8_t r = static_cast<std::uint8_t>(sdo_cmd::kUploadSegmentResponse | (toggle_ ? sdo_cmd::kToggle : 0) |
                                                 (last ? sdo_cmd::kLastSegment : 0));
      if (len < sdo_cmd::kMinSegmentData) r = static_cast<std::uint8_t>(r | ((sdo_cmd::kMinSegmentData - len) << 1));
      s[2] = r;
      s.insert(s.end(), data_.begin() + static_cast<long>(offset_), data_.begin() + static_cast<long>(offset_ + len));
      s.resize(std::max(s.size(), kCoeHeaderBytes + 1 + sdo_cmd::kMinSegmentData), 0);
      offset_ += len;
      toggle_ = !toggle_;
      if (last) phase_ = Phase::kNone;
      return reply(counter, s);
    }
    case sdo_cmd::kAbort: phase_ = Phase::kNone; return {};
    default: return abort(counter, index, sub, sdo_abort::kBadCommand);
  }
}

}  // namespace motion::ecatsim
