#include "drivers/canopen/socket_can_port.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "rt/clock.hpp"

namespace motion::drivers::canopen {
namespace {

[[noreturn]] void fail(const std::string& interface, const char* what) {
  throw std::runtime_error("SocketCAN " + interface + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

SocketCanPort::SocketCanPort(const std::string& interface) : SocketCanPort(interface, Options{}) {}

SocketCanPort::SocketCanPort(const std::string& interface, const Options& options) : interface_(interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    throw std::runtime_error("SocketCAN: invalid interface name '" + interface + "'");
  }
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) fail(interface, "socket(PF_CAN) failed (no CAN support in this kernel?)");
  try {
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
    if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) fail(interface, "no such interface");
    const int on = 1;
    if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)) < 0) fail(interface, "SO_TIMESTAMPNS");
    if (options.error_frames) {
      const can_err_mask_t mask = CAN_ERR_MASK;
      if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof(mask)) < 0) {
        fail(interface, "CAN_RAW_ERR_FILTER");
      }
    }
    if (options.receive_own) {
      if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &on, sizeof(on)) < 0) {
        fail(interface, "CAN_RAW_RECV_OWN_MSGS");
      }
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) < 0) fail(interface, "bind");
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

SocketCanPort::~SocketCanPort() {
  if (fd_ >= 0) ::close(fd_);
}

namespace {

can_frame to_kernel(const CanFrame& frame) noexcept {
  can_frame f{};
  f.can_id = frame.id & (frame.is_error() ? CAN_ERR_MASK : CAN_SFF_MASK);
  if ((frame.flags & CanFrame::kRtr) != 0) f.can_id |= CAN_RTR_FLAG;
  if (frame.is_error()) f.can_id |= CAN_ERR_FLAG;
  f.len = frame.len > 8 ? 8 : frame.len;
  std::memcpy(f.data, frame.data.data(), 8);
  return f;
}

}  // namespace

bool SocketCanPort::send(const CanFrame& frame) noexcept {
  if (batching_) {
    if (tx_count_ == kBatch && !flush()) {
      batching_ = true;
      return false;
    }
    batching_ = true;
    tx_[tx_count_++] = to_kernel(frame);
    return true;
  }
  const can_frame f = to_kernel(frame);
  const ssize_t n = ::send(fd_, &f, sizeof(f), MSG_DONTWAIT);
  return n == static_cast<ssize_t>(sizeof(f));
}

bool SocketCanPort::flush() noexcept {
  batching_ = false;
  if (tx_count_ == 0) return true;
  std::array<mmsghdr, kBatch> msgs{};
  std::array<iovec, kBatch> iov{};
  for (std::size_t i = 0; i < tx_count_; ++i) {
    iov[i] = iovec{&tx_[i], sizeof(can_frame)};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
  }
  const int n = ::sendmmsg(fd_, msgs.data(), static_cast<unsigned>(tx_count_), MSG_DONTWAIT);
  const bool all = n == static_cast<int>(tx_count_);
  tx_count_ = 0;
  return all;
}

bool SocketCanPort::refill() noexcept {
  for (std::size_t i = 0; i < kBatch; ++i) {
    rx_iov_[i] = iovec{&rx_[i], sizeof(can_frame)};
    rx_msgs_[i] = mmsghdr{};
    rx_msgs_[i].msg_hdr.msg_iov = &rx_iov_[i];
    rx_msgs_[i].msg_hdr.msg_iovlen = 1;
    rx_msgs_[i].msg_hdr.msg_control = rx_control_[i].data();
    rx_msgs_[i].msg_hdr.msg_controllen = rx_control_[i].size();
  }
  const int n = ::recvmmsg(fd_, rx_msgs_.data(), kBatch, MSG_DONTWAIT, nullptr);
  rx_next_ = 0;
  rx_count_ = n > 0 ? static_cast<std::size_t>(n) : 0;
  rx_short_batch_ = rx_count_ > 0 && rx_count_ < kBatch;
  return rx_count_ > 0;
}

void SocketCanPort::calibrate_offset() noexcept {
  const rt::Nanos m1 = rt::monotonic_now();
  const rt::Nanos real = rt::realtime_now();
  const rt::Nanos m2 = rt::monotonic_now();
  realtime_offset_.offer(m1, real, m2);
}

bool SocketCanPort::receive(CanFrame& frame) noexcept {
  if (rx_next_ >= rx_count_) {
    // A short batch emptied the socket: say "none waiting" once without asking the kernel again,
    // so that reading a cycle's frames costs one system call. The next call reads afresh.
    if (rx_short_batch_) {
      rx_short_batch_ = false;
      return false;
    }
    if (!refill()) return false;
  }
  const std::size_t i = rx_next_++;
  const can_frame& f = rx_[i];
  msghdr& msg = rx_msgs_[i].msg_hdr;
  if (rx_msgs_[i].msg_len != sizeof(can_frame)) return receive(frame);
  frame = CanFrame{};
  if ((f.can_id & CAN_ERR_FLAG) != 0) {
    frame.flags |= CanFrame::kError;
    frame.id = f.can_id & CAN_ERR_MASK;
  } else {
    frame.id = f.can_id & ((f.can_id & CAN_EFF_FLAG) != 0 ? CAN_EFF_MASK : CAN_SFF_MASK);
    if ((f.can_id & CAN_RTR_FLAG) != 0) frame.flags |= CanFrame::kRtr;
  }
  if ((msg.msg_flags & MSG_CONFIRM) != 0) frame.flags |= CanFrame::kEcho;
  frame.len = f.len > 8 ? 8 : f.len;
  std::memcpy(frame.data.data(), f.data, 8);
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof(ts));
      const rt::Nanos real = static_cast<rt::Nanos>(ts.tv_sec) * rt::kNanosPerSecond + ts.tv_nsec;
      if (offset_taken_real_ == 0 || real - offset_taken_real_ > 100 * rt::kNanosPerMilli ||
          real < offset_taken_real_) {
        calibrate_offset();
        offset_taken_real_ = real;
      }
      frame.rx_ns = real - realtime_offset_.offset();
    }
  }
  if (frame.rx_ns == 0) frame.rx_ns = rt::monotonic_now();
  return true;
}

bool SocketCanPort::wait_readable(rt::Nanos timeout_ns) noexcept {
  pollfd p{fd_, POLLIN, 0};
  const rt::Nanos t = timeout_ns <= 0 ? 0 : timeout_ns;
  const timespec ts{static_cast<time_t>(t / rt::kNanosPerSecond), static_cast<long>(t % rt::kNanosPerSecond)};
  return ::ppoll(&p, 1, &ts, nullptr) > 0;
}

}  // namespace motion::drivers::canopen
