#include "drivers/canopen/heartbeat.hpp"

namespace motion::drivers::canopen {

void HeartbeatConsumer::on_heartbeat(NmtState state, rt::Nanos t) noexcept {
  if (lost_) return;  // latched: a node that came back must be brought up again deliberately
  state_ = state;
  last_ = t;
  armed_ = true;
}

bool HeartbeatConsumer::check(rt::Nanos now) noexcept {
  if (!armed_ || lost_ || time_ns_ <= 0) return false;
  if (now - last_ > time_ns_) {
    lost_ = true;
    return true;
  }
  return false;
}

void HeartbeatConsumer::reset() noexcept {
  armed_ = false;
  lost_ = false;
  last_ = 0;
  state_ = NmtState::kBootUp;
}

bool HeartbeatProducer::due(rt::Nanos now) noexcept {
  if (period_ <= 0) return false;
  if (!started_ || now >= next_) {
    // From now, not from the missed slot: a late cycle never sends a burst of heartbeats.
    next_ = (started_ && now - next_ < period_ ? next_ : now) + period_;
    started_ = true;
    return true;
  }
  return false;
}

}  // namespace motion::drivers::canopen
