#include "drivers/ethercat/raw_socket_port.hpp"

#include <arpa/inet.h>
#include <linux/ethtool.h>
#include <linux/if_packet.h>
#include <linux/net_tstamp.h>
#include <linux/sockios.h>
#include <net/ethernet.h>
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

namespace motion::drivers::ethercat {
namespace {
std::runtime_error sys_error(const std::string& what, const std::string& interface) {
  return std::runtime_error("ethercat port on " + interface + ": " + what + ": " + std::strerror(errno));
}
}  // namespace

RawSocketPort::RawSocketPort(const std::string& interface) : interface_(interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    throw std::runtime_error("ethercat port: interface name '" + interface + "' is empty or too long");
  }
  fd_ = ::socket(AF_PACKET, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, htons(kEtherType));
  if (fd_ < 0) throw sys_error("socket(AF_PACKET) (needs CAP_NET_RAW)", interface);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    const auto e = sys_error("no such interface", interface);
    ::close(fd_);
    throw e;
  }
  ifindex_ = ifr.ifr_ifindex;
  if (::ioctl(fd_, SIOCGIFHWADDR, &ifr) == 0) std::memcpy(mac_.data(), ifr.ifr_hwaddr.sa_data, 6);
  sockaddr_ll addr{};
  addr.sll_family = AF_PACKET;
  addr.sll_protocol = htons(kEtherType);
  addr.sll_ifindex = ifindex_;
  // Bound to one interface and one EtherType: frames of any other interface never reach us.
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const auto e = sys_error("bind", interface);
    ::close(fd_);
    throw e;
  }
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one);
#ifdef PACKET_IGNORE_OUTGOING
  ::setsockopt(fd_, SOL_PACKET, PACKET_IGNORE_OUTGOING, &one, sizeof one);
#endif
  // Transmit stamps without the frame looped back (OPT_TSONLY), read from the error queue.
  const int ts = SOF_TIMESTAMPING_TX_SOFTWARE | SOF_TIMESTAMPING_SOFTWARE | SOF_TIMESTAMPING_OPT_TSONLY;
  tx_stamps_ = ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPING, &ts, sizeof ts) == 0;
  const int buf = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &buf, sizeof buf);
}

RawSocketPort::~RawSocketPort() {
  if (fd_ >= 0) ::close(fd_);
}

namespace {
// CLOCK_REALTIME kernel stamps onto the cycle's CLOCK_MONOTONIC.
rt::Nanos to_mono(const timespec& ts) noexcept {
  return ts.tv_sec * rt::kNanosPerSecond + ts.tv_nsec - rt::realtime_now() + rt::monotonic_now();
}
}  // namespace

bool RawSocketPort::send(const std::uint8_t* frame, std::size_t len) noexcept {
  const ssize_t n = ::send(fd_, frame, len, MSG_DONTWAIT);
  last_tx_ns_ = 0;
  if (tx_stamps_) {
    // The stamp is queued while send() runs (the driver stamps as it hands the frame on); reading
    // the queue empty also keeps stamps of frames nobody asked about from piling up.
    for (int k = 0; k < 4; ++k) {
      alignas(cmsghdr) char control[256];
      msghdr msg{};
      msg.msg_control = control;
      msg.msg_controllen = sizeof control;
      if (::recvmsg(fd_, &msg, MSG_ERRQUEUE | MSG_DONTWAIT) < 0) break;
      for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPING) {
          timespec t[3];
          std::memcpy(t, CMSG_DATA(c), sizeof t);
          if (t[0].tv_sec != 0 || t[0].tv_nsec != 0) last_tx_ns_ = to_mono(t[0]);
        }
      }
    }
  }
  return n == static_cast<ssize_t>(len);
}

bool RawSocketPort::last_send_ns(rt::Nanos& mono_ns) noexcept {
  if (last_tx_ns_ == 0) return false;
  mono_ns = last_tx_ns_;
  return true;
}

bool RawSocketPort::receive(std::uint8_t* buf, std::size_t cap, std::size_t& len, rt::Nanos& rx_ns) noexcept {
  iovec iov{buf, cap};
  alignas(cmsghdr) char control[256];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n <= 0) return false;
  len = static_cast<std::size_t>(n);
  rx_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      rx_ns = to_mono(ts);
    }
  }
  if (rx_ns == 0) rx_ns = rt::monotonic_now();
  return true;
}

bool RawSocketPort::wait_readable(rt::Nanos timeout_ns) noexcept {
  pollfd p{fd_, POLLIN, 0};
  const int ms = timeout_ns <= 0 ? 0 : static_cast<int>((timeout_ns + rt::kNanosPerMilli - 1) / rt::kNanosPerMilli);
  return ::poll(&p, 1, ms) > 0;
}

bool RawSocketPort::link_up() noexcept {
  // The carrier itself (ETHTOOL_GLINK): IFF_RUNNING from SIOCGIFFLAGS can lag or stay set when
  // the peer goes down.
  ethtool_value ev{};
  ev.cmd = ETHTOOL_GLINK;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface_.c_str(), IFNAMSIZ - 1);
  ifr.ifr_data = reinterpret_cast<char*>(&ev);
  if (::ioctl(fd_, SIOCETHTOOL, &ifr) == 0) return ev.data != 0;
  if (::ioctl(fd_, SIOCGIFFLAGS, &ifr) < 0) return false;
  return (ifr.ifr_flags & IFF_UP) != 0 && (ifr.ifr_flags & IFF_RUNNING) != 0;
}

unsigned RawSocketPort::kernel_drops() {
  tpacket_stats st{};
  socklen_t l = sizeof st;
  if (::getsockopt(fd_, SOL_PACKET, PACKET_STATISTICS, &st, &l) < 0) return 0;
  return st.tp_drops;
}

}  // namespace motion::drivers::ethercat
