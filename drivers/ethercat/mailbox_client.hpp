#pragma once

#include <cstdint>
#include <vector>

#include "drivers/ethercat/coe.hpp"
#include "drivers/ethercat/mailbox.hpp"
#include "drivers/ethercat/transport.hpp"

namespace motion::drivers::ethercat {

/// Where one slave's standard mailbox lives (from its SII), as SM0 (out) and SM1 (in).
struct MailboxLayout {
  std::uint16_t out_start = 0, out_size = 0;  ///< SM0: master → slave
  std::uint16_t in_start = 0, in_size = 0;    ///< SM1: slave → master
};

/// The master's side of one slave's mailbox: writes a message into SM0 (the write of its last
/// byte hands it over), waits for SM1's "mailbox full" and reads SM1 whole (which frees it).
/// Emergencies that arrive while an answer is awaited are kept for the caller. Non-RT.
class MailboxClient {
 public:
  MailboxClient(Transport& transport, std::uint16_t station, const MailboxLayout& layout, rt::Nanos timeout_ns) noexcept
      : t_(transport), station_(station), layout_(layout), timeout_ns_(timeout_ns) {}

  /// Sends `payload` as a message of `type`. Throws TransportError when SM0 stays full.
  void send(std::uint8_t type, const std::vector<std::uint8_t>& payload);
  /// Waits for the next message that is not an emergency; returns it from its mailbox header on.
  /// Throws TransportError on time-out, or naming a mailbox error reply.
  std::vector<std::uint8_t> receive();
  /// Reads SM1 if it is full, whatever it holds (drains stale messages). Returns true if it was.
  bool drain_one();

  const std::vector<CoeEmergency>& emergencies() const noexcept { return emergencies_; }
  std::uint16_t station() const noexcept { return station_; }
  const MailboxLayout& layout() const noexcept { return layout_; }

 private:
  Transport& t_;
  std::uint16_t station_;
  MailboxLayout layout_;
  rt::Nanos timeout_ns_;
  std::uint8_t counter_ = 0;
  std::vector<CoeEmergency> emergencies_;
};

}  // namespace motion::drivers::ethercat
