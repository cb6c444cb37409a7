#include "daemon/cycle/flight_recorder.hpp"

#include <stdexcept>

namespace motion::daemon {

FlightRecorder::FlightRecorder(std::size_t groups, std::size_t cycles)
    : groups_(groups), cycles_(cycles), ring_(groups * cycles), written_(groups, 0) {
  if (cycles == 0) throw std::invalid_argument("flight recorder: needs at least one cycle");
}

void FlightRecorder::record(const CycleSample& sample) noexcept {
  const std::uint64_t requested = requested_.load(std::memory_order_acquire);
  if (requested != released_.load(std::memory_order_acquire)) {
    acked_.store(requested, std::memory_order_release);
    skipped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const std::size_t g = sample.group;
  if (g >= groups_) return;
  ring_[g * cycles_ + written_[g] % cycles_] = sample;
  ++written_[g];
}

// Only the reader writes requested_ and released_, so its own relaxed reads of them are exact.
void FlightRecorder::request_freeze() noexcept {
  const std::uint64_t current = requested_.load(std::memory_order_relaxed);
  if (current == released_.load(std::memory_order_relaxed)) requested_.store(current + 1, std::memory_order_release);
}

bool FlightRecorder::frozen() const noexcept {
  const std::uint64_t current = requested_.load(std::memory_order_relaxed);
  return current != released_.load(std::memory_order_relaxed) && acked_.load(std::memory_order_acquire) == current;
}

std::vector<CycleSample> FlightRecorder::snapshot(std::size_t group) const {
  if (!frozen()) throw std::logic_error("flight recorder: snapshot while not frozen");
  if (group >= groups_) throw std::out_of_range("flight recorder: group");
  const std::uint64_t n = written_[group];
  const std::size_t count = n < cycles_ ? static_cast<std::size_t>(n) : cycles_;
  std::vector<CycleSample> out;
  out.reserve(count);
  for (std::uint64_t i = n - count; i < n; ++i) out.push_back(ring_[group * cycles_ + i % cycles_]);
  return out;
}

void FlightRecorder::release() noexcept {
  released_.store(requested_.load(std::memory_order_relaxed), std::memory_order_release);
}

}  // namespace motion::daemon
