#pragma once

#include <linux/can.h>
#include <sys/socket.h>

#include <array>
#include <ctime>
#include <string>

#include "drivers/canopen/can_port.hpp"
#include "drivers/canopen/wall_clock_offset.hpp"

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
  void begin_batch() noexcept override { batching_ = true; }
  bool flush() noexcept override;                          ///< RT-safe: one sendmmsg
  int fd() const noexcept { return fd_; }
  const std::string& interface() const noexcept { return interface_; }

 private:
  bool refill() noexcept;

  // System calls are the expensive part of a cycle (inside user-mode Linux each one costs tens to
  // hundreds of µs), so frames go out with one sendmmsg and come in with one recvmmsg per batch.
  static constexpr std::size_t kBatch = 32;
  std::string interface_;
  int fd_ = -1;
  bool batching_ = false;
  std::array<can_frame, kBatch> tx_{};
  std::size_t tx_count_ = 0;
  std::array<can_frame, kBatch> rx_{};
  std::array<mmsghdr, kBatch> rx_msgs_{};
  std::array<iovec, kBatch> rx_iov_{};
  std::array<std::array<char, 64>, kBatch> rx_control_{};
  std::size_t rx_count_ = 0, rx_next_ = 0;
  bool rx_short_batch_ = false;  ///< the last recvmmsg returned fewer than kBatch frames
  // CLOCK_REALTIME − CLOCK_MONOTONIC, measured again at most every 100 ms of frame time (or at
  // once when the frame stamps go backwards): the kernel stamps frames on REALTIME, the cycle
  // works on MONOTONIC.
  WallClockOffset realtime_offset_;
  rt::Nanos offset_taken_real_ = 0;
  void calibrate_offset() noexcept;
};

}  // namespace motion::drivers::canopen
