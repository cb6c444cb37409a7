#include "drivers/ethercat/transport.hpp"

#include <cstdio>
#include <cstring>

#include "rt/clock.hpp"

namespace motion::drivers::ethercat {

std::uint16_t Transport::exchange(Command cmd, std::uint32_t address, std::uint8_t* data, std::uint16_t len) {
  for (int attempt = 0; attempt <= retries_; ++attempt) {
    const std::uint8_t idx = ++index_;
    tx_.begin(port_.mac());
    const int at = tx_.add(cmd, idx, address, len, data);
    if (at < 0) throw TransportError(std::string("datagram ") + command_name(cmd) + " of " + std::to_string(len) + " bytes does not fit a frame");
    const std::size_t n = tx_.finish();
    last_tx_ns_ = clock_.now();
    if (!port_.send(tx_.bytes(), n)) {
      ++lost_;
      continue;
    }
    rt::Nanos stamped = 0;
    if (port_.last_send_ns(stamped)) last_tx_ns_ = stamped;
    const rt::Nanos deadline = last_tx_ns_ + timeout_ns_;
    for (;;) {
      std::size_t got = 0;
      rt::Nanos rx = 0;
      if (port_.receive(rx_, sizeof rx_, got, rx)) {
        ParsedFrame f;
        if (parse_frame(rx_, got, f) != FrameError::kNone || f.count != 1) continue;
        const DatagramView& d = f.datagram[0];
        if (d.index != idx || d.cmd != cmd || d.length != len) continue;  // a late answer to an earlier try
        if (data != nullptr) std::memcpy(data, d.data, len);
        last_rx_ns_ = rx;
        return d.wkc();
      }
      const rt::Nanos left = deadline - clock_.now();
      if (left <= 0) break;
      port_.wait_readable(left);
    }
    ++lost_;
  }
  throw TransportError(std::string(command_name(cmd)) + " of register 0x" +
                       [&] {
                         char b[8];
                         std::snprintf(b, sizeof b, "%04X", static_cast<unsigned>(address >> 16));
                         return std::string(b);
                       }() +
                       ": no answer within " + std::to_string(timeout_ns_ / rt::kNanosPerMicro) + " us after " +
                       std::to_string(retries_ + 1) + " tries (link down or no slave)");
}

std::uint16_t Transport::fprd(std::uint16_t station, std::uint16_t ado, void* data, std::uint16_t len) {
  return exchange(Command::kFprd, physical_address(station, ado), static_cast<std::uint8_t*>(data), len);
}
std::uint16_t Transport::fpwr(std::uint16_t station, std::uint16_t ado, const void* data, std::uint16_t len) {
  std::uint8_t buf[kMaxDatagramData];
  std::memcpy(buf, data, len);
  return exchange(Command::kFpwr, physical_address(station, ado), buf, len);
}
std::uint16_t Transport::aprd(std::uint16_t position, std::uint16_t ado, void* data, std::uint16_t len) {
  return exchange(Command::kAprd, physical_address(auto_increment_adp(position), ado), static_cast<std::uint8_t*>(data), len);
}
std::uint16_t Transport::apwr(std::uint16_t position, std::uint16_t ado, const void* data, std::uint16_t len) {
  std::uint8_t buf[kMaxDatagramData];
  std::memcpy(buf, data, len);
  return exchange(Command::kApwr, physical_address(auto_increment_adp(position), ado), buf, len);
}
std::uint16_t Transport::brd(std::uint16_t ado, void* data, std::uint16_t len) {
  std::memset(data, 0, len);
  return exchange(Command::kBrd, physical_address(0, ado), static_cast<std::uint8_t*>(data), len);
}
std::uint16_t Transport::bwr(std::uint16_t ado, const void* data, std::uint16_t len) {
  std::uint8_t buf[kMaxDatagramData];
  std::memcpy(buf, data, len);
  return exchange(Command::kBwr, physical_address(0, ado), buf, len);
}

void Transport::write_checked(std::uint16_t station, std::uint16_t ado, const void* data, std::uint16_t len,
                              const std::string& what) {
  if (fpwr(station, ado, data, len) != 1) {
    throw TransportError(what + ": the slave did not take the write (working counter not 1)");
  }
}
void Transport::read_checked(std::uint16_t station, std::uint16_t ado, void* data, std::uint16_t len,
                             const std::string& what) {
  if (fprd(station, ado, data, len) != 1) {
    throw TransportError(what + ": the slave did not answer the read (working counter not 1)");
  }
}

}  // namespace motion::drivers::ethercat
