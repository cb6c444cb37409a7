#include "drivers/ethercat/memory_port.hpp"

#include <algorithm>
#include <cstring>

namespace motion::drivers::ethercat {

bool MemoryPort::send(const std::uint8_t* frame, std::size_t len) noexcept {
  if (len > kMaxFrameBytes) return false;
  ++sent;
  std::memcpy(last_sent.data(), frame, len);
  last_sent_len = len;
  if (!link_up_) return true;  // handed to a dead link: gone, as on the wire
  if (count_ == kQueue) return false;
  Slot& s = ring_[(head_ + count_) % kQueue];
  std::memcpy(s.bytes.data(), frame, len);
  s.len = len;
  const rt::Nanos now = clock_.now();
  if (!segment_.process(s.bytes.data(), s.len, s.bytes.size(), now)) return true;
  s.rx_ns = now + round_trip_ns;
  ++count_;
  // On simulated time the round trip takes its time, as on a wire.
  if (sim_ != nullptr) sim_->advance(round_trip_ns);
  return true;
}

bool MemoryPort::wait_readable(rt::Nanos timeout_ns) noexcept {
  if (count_ == 0 && sim_ != nullptr) sim_->advance(timeout_ns > 0 ? timeout_ns : 1);
  return count_ > 0;
}

bool MemoryPort::receive(std::uint8_t* buf, std::size_t cap, std::size_t& len, rt::Nanos& rx_ns) noexcept {
  if (count_ == 0) return false;
  const Slot& s = ring_[head_];
  len = std::min(s.len, cap);
  std::memcpy(buf, s.bytes.data(), len);
  rx_ns = s.rx_ns;
  head_ = (head_ + 1) % kQueue;
  --count_;
  return true;
}

}  // namespace motion::drivers::ethercat
