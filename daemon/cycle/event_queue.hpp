#pragma once

#include <cstdint>
#include <memory>

#include "rt/capacities.hpp"
#include "rt/event.hpp"
#include "rt/event_sink.hpp"
#include "rt/spsc_queue.hpp"

namespace motion::daemon {

/// The RT → non-RT event queue. Faults may use the whole queue; warnings and information stop
/// at `kFaultReserve` free slots, so a storm of warnings can never crowd out a fault. Sequence
/// numbers are given only to events that enter the queue, so the reader sees no gaps; refused
/// events are counted.
class EventQueue final : public rt::EventSink {
 public:
  static constexpr std::size_t kCapacity = rt::kEventQueueDepth;
  static constexpr std::size_t kFaultReserve = rt::kEventFaultReserve;

  EventQueue() : queue_(std::make_unique<rt::SpscQueue<rt::Event, kCapacity>>()) {}

  /// Sets the cycle and t_k stamped on events posted until the next call. RT-safe.
  void begin_cycle(std::uint64_t cycle, rt::Nanos t_k) noexcept {
    cycle_ = cycle;
    t_k_ = t_k;
  }

  /// Sets who is posting until the next call. RT-safe.
  void set_source(rt::EventSource source, std::size_t index) noexcept {
    source_ = source;
    source_index_ = static_cast<std::uint8_t>(index);
  }

  /// RT-safe; producer side.
  void post(rt::Severity severity, rt::EventCode code, int axis, double value = 0.0, double limit = 0.0,
            const std::uint8_t* raw = nullptr, std::size_t raw_len = 0) noexcept override;

  /// Non-RT consumer side.
  bool pop(rt::Event& out) noexcept { return queue_->try_pop(out); }
  std::uint64_t dropped() const noexcept { return queue_->dropped(); }

 private:
  std::unique_ptr<rt::SpscQueue<rt::Event, kCapacity>> queue_;
  std::uint64_t next_sequence_ = 1;
  std::uint64_t cycle_ = 0;
  rt::Nanos t_k_ = 0;
  rt::EventSource source_ = rt::EventSource::kLoop;
  std::uint8_t source_index_ = 0;
};

}  // namespace motion::daemon
