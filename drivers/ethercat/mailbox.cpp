#include "drivers/ethercat/mailbox.hpp"

#include "drivers/ethercat/byte_order.hpp"

namespace motion::drivers::ethercat {

void encode_mailbox_header(const MailboxHeader& h, std::uint8_t* p) noexcept {
  put_u16(p, h.length);
  put_u16(p + 2, h.address);
  p[4] = static_cast<std::uint8_t>((h.channel & 0x3F) | ((h.priority & 0x03) << 6));
  p[5] = static_cast<std::uint8_t>((h.type & 0x0F) | ((h.counter & 0x07) << 4));
}

bool decode_mailbox_header(const std::uint8_t* p, std::size_t len, MailboxHeader& h) noexcept {
  if (p == nullptr || len < kMailboxHeaderBytes) return false;
  h.length = get_u16(p);
  h.address = get_u16(p + 2);
  h.channel = p[4] & 0x3F;
  h.priority = static_cast<std::uint8_t>(p[4] >> 6);
  h.type = p[5] & 0x0F;
  h.counter = static_cast<std::uint8_t>((p[5] >> 4) & 0x07);
  return h.length <= len - kMailboxHeaderBytes;
}

const char* mailbox_error_text(std::uint16_t code) noexcept {
  switch (code) {
    case mailbox_error::kSyntax: return "syntax of the mailbox header is wrong";
    case mailbox_error::kUnsupportedProtocol: return "mailbox protocol not supported";
    case mailbox_error::kInvalidChannel: return "channel field contains a wrong value";
    case mailbox_error::kServiceNotSupported: return "service not supported";
    case mailbox_error::kInvalidHeader: return "invalid mailbox header";
    case mailbox_error::kSizeTooShort: return "received mailbox data too short";
    case mailbox_error::kNoMoreMemory: return "no more memory in the slave";
    case mailbox_error::kInvalidSize: return "length of data is inconsistent";
    default: return "unknown mailbox error";
  }
}

}  // namespace motion::drivers::ethercat
