#pragma once

#include <array>
#include <cstdint>

#include "drivers/ethercat/ecat_port.hpp"
#include "rt/clock.hpp"

namespace motion::drivers::ethercat {

/// What sits at the other end of an in-memory port: a simulated segment that processes a frame
/// in place, as the slaves would on the wire. Returns false to lose the frame.
class FrameProcessor {
 public:
  virtual ~FrameProcessor() = default;
  /// `arrival_ns`: when the frame reaches the first slave. May change `len` (never beyond `cap`).
  virtual bool process(std::uint8_t* frame, std::size_t& len, std::size_t cap, rt::Nanos arrival_ns) noexcept = 0;
};

/// An EtherCAT port for unit tests: every frame sent goes straight through `segment` and, unless
/// lost there, waits to be received, stamped `round_trip_ns` after it was sent on `clock`. Fixed
/// ring, no heap: RT-safe, so the cycle can be run under the allocation trap against it. With a
/// simulated clock, each frame advances it by the round trip.
class MemoryPort final : public EcatPort {
 public:
  static constexpr std::size_t kQueue = 16;
  MemoryPort(FrameProcessor& segment, rt::Clock& clock, rt::SimClock* sim = nullptr) noexcept
      : segment_(segment), clock_(clock), sim_(sim) {}

  bool send(const std::uint8_t* frame, std::size_t len) noexcept override;
  bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& len, rt::Nanos& rx_ns) noexcept override;
  /// With a simulated clock, waiting for nothing lets the time pass, so time-outs expire.
  bool wait_readable(rt::Nanos timeout_ns) noexcept override;
  MacAddress mac() const noexcept override { return {0x02, 0x00, 0x00, 0x00, 0x00, 0x01}; }
  bool link_up() noexcept override { return link_up_; }

  rt::Nanos round_trip_ns = 20 * rt::kNanosPerMicro;
  bool link_up_ = true;
  /// Frames sent so far, and the last one (for tests that look at the wire).
  std::uint64_t sent = 0;
  std::array<std::uint8_t, kMaxFrameBytes> last_sent{};
  std::size_t last_sent_len = 0;

 private:
  struct Slot {
    std::array<std::uint8_t, kMaxFrameBytes> bytes;
    std::size_t len;
    rt::Nanos rx_ns;
  };
  FrameProcessor& segment_;
  rt::Clock& clock_;
  rt::SimClock* sim_;
  std::array<Slot, kQueue> ring_{};
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace motion::drivers::ethercat
