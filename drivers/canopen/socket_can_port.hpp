#pragma once

#include <string>

#include "drivers/canopen/can_port.hpp"

namespace motion::drivers::canopen {

/// CanPort on a SocketCAN raw socket (AF_CAN, CAN_RAW), non-blocking.
/// Every received frame carries the kernel's RX stamp (SO_TIMESTAMPNS), moved from
/// CLOCK_REALTIME onto CLOCK_MONOTONIC at receive time. Controller error frames are enabled
/// (CAN_ERR_MASK) and arrive with CanFrame::kError. With `receive_own`, our own frames come back
/// flagged kEcho once they were sent, stamped by the kernel: the DC reference for SYNC.
class SocketCanPort final : public CanPort {
 public:
  struct Options {
    bool receive_own = false;
    bool error_frames = true;
  };
  /// Opens and binds the socket. Throws std::runtime_error naming the interface and errno. Non-RT.
  explicit SocketCanPort(const std::string& interface);
  SocketCanPort(const std::string& interface, const Options& options);
  ~SocketCanPort() override;
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;

  bool send(const CanFrame& frame) noexcept override;     ///< RT-safe
  bool receive(CanFrame& frame) noexcept override;        ///< RT-safe
  bool wait_readable(rt::Nanos timeout_ns) noexcept override;
  int fd() const noexcept { return fd_; }
  const std::string& interface() const noexcept { return interface_; }

 private:
  std::string interface_;
  int fd_ = -1;
};

}  // namespace motion::drivers::canopen
