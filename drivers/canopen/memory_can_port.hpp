#pragma once

#include <deque>
#include <memory>
#include <vector>

#include "drivers/canopen/can_port.hpp"

namespace motion::drivers::canopen {

/// An in-process CAN segment for unit tests: every frame one endpoint sends reaches every other
/// endpoint (and the sender itself as an echo). Not RT-safe (std::deque); never used in the cycle
/// outside tests.
class MemoryCanBus {
 public:
  class Endpoint final : public CanPort {
   public:
    bool send(const CanFrame& frame) noexcept override;
    bool receive(CanFrame& frame) noexcept override;
    bool wait_readable(rt::Nanos) noexcept override { return !rx_.empty(); }
    std::deque<CanFrame>& queue() noexcept { return rx_; }
    bool receive_own = false;  ///< deliver our own frames back flagged kEcho

   private:
    friend class MemoryCanBus;
    MemoryCanBus* bus_ = nullptr;
    std::deque<CanFrame> rx_;
  };

  /// A new endpoint on the segment; the bus keeps ownership.
  Endpoint& add_endpoint();
  /// Every frame sent so far, in order (a candump of the segment).
  const std::vector<CanFrame>& log() const noexcept { return log_; }
  /// Time stamped onto delivered frames.
  rt::Nanos now = 0;

 private:
  void deliver(const Endpoint& from, const CanFrame& frame);
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::vector<CanFrame> log_;
};

}  // namespace motion::drivers::canopen
