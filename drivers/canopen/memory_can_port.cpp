#include "drivers/canopen/memory_can_port.hpp"

namespace motion::drivers::canopen {

bool MemoryCanBus::Endpoint::send(const CanFrame& frame) noexcept {
  if (bus_ == nullptr) return false;
  bus_->deliver(*this, frame);
  return true;
}

bool MemoryCanBus::Endpoint::receive(CanFrame& frame) noexcept {
  if (rx_.empty()) return false;
  frame = rx_.front();
  rx_.pop_front();
  return true;
}

MemoryCanBus::Endpoint& MemoryCanBus::add_endpoint() {
  endpoints_.push_back(std::make_unique<Endpoint>());
  endpoints_.back()->bus_ = this;
  return *endpoints_.back();
}

void MemoryCanBus::deliver(const Endpoint& from, const CanFrame& frame) {
  CanFrame f = frame;
  f.rx_ns = now;
  f.flags = static_cast<std::uint8_t>(f.flags & ~CanFrame::kEcho);
  log_.push_back(f);
  for (auto& e : endpoints_) {
    if (e.get() == &from) {
      if (e->receive_own) {
        CanFrame echo = f;
        echo.flags = static_cast<std::uint8_t>(echo.flags | CanFrame::kEcho);
        e->rx_.push_back(echo);
      }
      continue;
    }
    e->rx_.push_back(f);
  }
}

}  // namespace motion::drivers::canopen
