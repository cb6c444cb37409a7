#pragma once

#include <string>

#include "drivers/ethercat/ecat_port.hpp"

namespace motion::drivers::ethercat {

/// EtherCAT on one Ethernet interface through an AF_PACKET socket bound to that interface and to
/// EtherType 0x88A4 only: no promiscuous mode (slaves answer to the broadcast address), our own
/// outgoing frames are not looped back, and every received frame carries the kernel's receive
/// time (SO_TIMESTAMPNS) and every sent one the kernel's transmit time (SO_TIMESTAMPING, software
/// stamps taken by the driver as the frame goes out). The constructor throws std::runtime_error naming the interface; send and
/// receive use no heap and never block.
class RawSocketPort final : public EcatPort {
 public:
  explicit RawSocketPort(const std::string& interface);
  ~RawSocketPort() override;
  RawSocketPort(const RawSocketPort&) = delete;
  RawSocketPort& operator=(const RawSocketPort&) = delete;

  bool send(const std::uint8_t* frame, std::size_t len) noexcept override;
  bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& len, rt::Nanos& rx_ns) noexcept override;
  bool wait_readable(rt::Nanos timeout_ns) noexcept override;
  MacAddress mac() const noexcept override { return mac_; }
  bool link_up() noexcept override;
  bool last_send_ns(rt::Nanos& mono_ns) noexcept override;

  const std::string& interface() const noexcept { return interface_; }
  /// Frames the kernel dropped because our receive buffer was full (PACKET_STATISTICS). Non-RT.
  unsigned kernel_drops();

 private:
  std::string interface_;
  int fd_ = -1;
  int ifindex_ = 0;
  MacAddress mac_{};
  bool tx_stamps_ = false;
  rt::Nanos last_tx_ns_ = 0;
};

}  // namespace motion::drivers::ethercat
