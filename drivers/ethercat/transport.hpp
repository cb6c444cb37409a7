#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "drivers/ethercat/ecat_port.hpp"
#include "drivers/ethercat/frame.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::ethercat {

/// A datagram that did not come back (after its retries).
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Set-up traffic: one datagram per frame, sent and waited for, retried when lost. Frames that
/// return late (another index) are dropped. Non-RT: used by bring-up and tools, never the cycle.
class Transport {
 public:
  /// `clock`: CLOCK_MONOTONIC, or simulated time in tests (it must advance while the port waits).
  Transport(EcatPort& port, rt::Clock& clock, rt::Nanos timeout_ns, int retries) noexcept
      : port_(port), clock_(clock), timeout_ns_(timeout_ns), retries_(retries) {}

  /// Sends `cmd` to `address` with `len` bytes of `data` (updated with what comes back) and
  /// returns the working counter. Throws TransportError when no answer came.
  std::uint16_t exchange(Command cmd, std::uint32_t address, std::uint8_t* data, std::uint16_t len);

  std::uint16_t fprd(std::uint16_t station, std::uint16_t ado, void* data, std::uint16_t len);
  std::uint16_t fpwr(std::uint16_t station, std::uint16_t ado, const void* data, std::uint16_t len);
  std::uint16_t aprd(std::uint16_t position, std::uint16_t ado, void* data, std::uint16_t len);
  std::uint16_t apwr(std::uint16_t position, std::uint16_t ado, const void* data, std::uint16_t len);
  std::uint16_t brd(std::uint16_t ado, void* data, std::uint16_t len);
  std::uint16_t bwr(std::uint16_t ado, const void* data, std::uint16_t len);

  /// FPWR that must reach its slave (WKC 1); throws TransportError naming `what` otherwise.
  void write_checked(std::uint16_t station, std::uint16_t ado, const void* data, std::uint16_t len, const std::string& what);
  /// FPRD that must reach its slave.
  void read_checked(std::uint16_t station, std::uint16_t ado, void* data, std::uint16_t len, const std::string& what);

  /// Monotonic time just before the last exchange's frame was handed over, and when it came back.
  rt::Nanos last_tx_ns() const noexcept { return last_tx_ns_; }
  rt::Nanos last_rx_ns() const noexcept { return last_rx_ns_; }
  std::uint64_t frames_lost() const noexcept { return lost_; }
  EcatPort& port() noexcept { return port_; }
  rt::Clock& clock() noexcept { return clock_; }

 private:
  EcatPort& port_;
  rt::Clock& clock_;
  rt::Nanos timeout_ns_;
  int retries_;
  std::uint8_t index_ = 0;
  FrameBuilder tx_;
  std::uint8_t rx_[kMaxFrameBytes] = {};
  rt::Nanos last_tx_ns_ = 0, last_rx_ns_ = 0;
  std::uint64_t lost_ = 0;
};

}  // namespace motion::drivers::ethercat
