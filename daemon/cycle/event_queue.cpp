#include "daemon/cycle/event_queue.hpp"

#include <algorithm>

namespace motion::daemon {

void EventQueue::post(rt::Severity severity, rt::EventCode code, int axis, double value, double limit,
                      const std::uint8_t* raw, std::size_t raw_len) noexcept {
  rt::Event e;
  e.sequence = next_sequence_;
  e.cycle = cycle_;
  e.t_k = t_k_;
  e.severity = severity;
  e.code = code;
  e.source = source_;
  e.source_index = source_index_;
  e.axis = static_cast<std::int16_t>(axis);
  e.value = value;
  e.limit = limit;
  if (raw != nullptr) {
    e.raw_len = static_cast<std::uint8_t>(std::min(raw_len, e.raw.size()));
    std::copy_n(raw, e.raw_len, e.raw.begin());
  }
  const std::size_t reserve = severity == rt::Severity::kFault ? 0 : kFaultReserve;
  if (queue_->try_push(e, reserve)) ++next_sequence_;
}

}  // namespace motion::daemon
