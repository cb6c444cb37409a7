#include "drivers/ethercat/mailbox_client.hpp"

#include <string>

#include "drivers/ethercat/byte_order.hpp"
#include "drivers/ethercat/registers.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::ethercat {

void MailboxClient::send(std::uint8_t type, const std::vector<std::uint8_t>& payload) {
  const std::string who = "slave 0x" + std::to_string(station_) + " mailbox";
  if (payload.size() + kMailboxHeaderBytes > layout_.out_size) {
    throw TransportError(who + ": message of " + std::to_string(payload.size()) + " bytes exceeds SM0 (" +
                         std::to_string(layout_.out_size) + " bytes)");
  }
  std::vector<std::uint8_t> buf(layout_.out_size, 0);
  MailboxHeader h;
  h.length = static_cast<std::uint16_t>(payload.size());
  h.type = type;
  counter_ = static_cast<std::uint8_t>(counter_ % 7 + 1);  // 1..7, 0 is reserved
  h.counter = counter_;
  encode_mailbox_header(h, buf.data());
  std::copy(payload.begin(), payload.end(), buf.begin() + kMailboxHeaderBytes);
  const rt::Nanos deadline = t_.clock().now() + timeout_ns_;
  // WKC 0: SM0 still holds our previous message, the slave has not read it yet.
  while (t_.fpwr(station_, layout_.out_start, buf.data(), layout_.out_size) != 1) {
    if (t_.clock().now() > deadline) throw TransportError(who + ": SM0 stayed full");
  }
}

bool MailboxClient::drain_one() {
  std::uint8_t status = 0;
  if (t_.fprd(station_, static_cast<std::uint16_t>(reg::sync_manager(1) + 5), &status, 1) != 1) return false;
  if ((status & kSmStatusMailboxFull) == 0) return false;
  std::vector<std::uint8_t> buf(layout_.in_size);
  return t_.fprd(station_, layout_.in_start, buf.data(), layout_.in_size) == 1;
}

std::vector<std::uint8_t> MailboxClient::receive() {
  const std::string who = "slave 0x" + std::to_string(station_) + " mailbox";
  const rt::Nanos deadline = t_.clock().now() + timeout_ns_;
  std::vector<std::uint8_t> buf(layout_.in_size);
  for (;;) {
    std::uint8_t status = 0;
    const bool full = t_.fprd(station_, static_cast<std::uint16_t>(reg::sync_manager(1) + 5), &status, 1) == 1 &&
                      (status & kSmStatusMailboxFull) != 0;
    if (full && t_.fprd(station_, layout_.in_start, buf.data(), layout_.in_size) == 1) {
      MailboxHeader h;
      if (!decode_mailbox_header(buf.data(), buf.size(), h)) {
        throw TransportError(who + ": reply with an invalid mailbox header");
      }
      if (h.type == mailbox_type::kError) {
        const std::uint16_t detail = h.length >= 4 ? get_u16(buf.data() + kMailboxHeaderBytes + 2) : 0;
        throw TransportError(who + ": mailbox error 0x" + std::to_string(detail) + " (" + mailbox_error_text(detail) + ")");
      }
      CoeEmergency e;
      if (decode_coe_emergency(buf.data(), buf.size(), e)) {
        emergencies_.push_back(e);
        continue;
      }
      buf.resize(kMailboxHeaderBytes + h.length);
      return buf;
    }
    if (t_.clock().now() > deadline) {
      throw TransportError(who + ": no reply within " + std::to_string(timeout_ns_ / rt::kNanosPerMilli) + " ms");
    }
  }
}

}  // namespace motion::drivers::ethercat
