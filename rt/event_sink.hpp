#pragma once

#include <cstddef>
#include <cstdint>

#include "rt/event.hpp"

namespace motion::rt {

/// Where RT code reports an Event from inside the cycle: buses, axis groups and the loop post
/// here; the implementation stamps cycle, t_k, source and sequence. Every implementation is
/// RT-safe: post never blocks, allocates or throws. Thread: the RT thread only (one producer).
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void post(Severity severity, EventCode code, int axis, double value = 0.0, double limit = 0.0,
                    const std::uint8_t* raw = nullptr, std::size_t raw_len = 0) noexcept = 0;
};

}  // namespace motion::rt
