#include "drivers/ethercat/coe.hpp"

#include <cstring>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/mailbox.hpp"

namespace motion::drivers::ethercat {

bool decode_coe_emergency(const std::uint8_t* mbx, std::size_t len, CoeEmergency& out) noexcept {
  MailboxHeader h;
  if (!decode_mailbox_header(mbx, len, h) || h.type != mailbox_type::kCoe) return false;
  if (h.length < kCoeHeaderBytes + 8) return false;
  const std::uint8_t* p = mbx + kMailboxHeaderBytes;
  if (coe_service_of(get_u16(p)) != coe_service::kEmergency) return false;
  p += kCoeHeaderBytes;
  std::memcpy(out.raw.data(), p, 8);
  out.error_code = get_u16(p);
  out.error_register = p[2];
  std::memcpy(out.data.data(), p + 3, 5);
  return true;
}

}  // namespace motion::drivers::ethercat
