#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

namespace motion::rt {

/// Bounded single-producer single-consumer queue, lock-free and wait-free on both ends.
/// Capacity is a compile-time power of two; the storage lives inside the object, so allocate
/// the queue once before activation (e.g. with std::make_unique) and never again.
/// A full queue never blocks the producer: `try_push` fails and the drop is counted.
template <typename T, std::size_t Capacity>
class SpscQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "queue elements are copied across threads as values");

 public:
  static constexpr std::size_t capacity() noexcept { return Capacity; }

  /// Producer side. Pushes unless fewer than `reserve` + 1 slots are free; the reserve keeps
  /// room for high-priority items (faults) that push with reserve 0. Counts a drop on failure.
  /// RT-safe.
  bool try_push(const T& item, std::size_t reserve = 0) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);  // only the producer writes head_
    if (Capacity - (head - tail_cache_) <= reserve) {
      // Acquire pairs with the consumer's release of tail_: the slot it freed is no longer read.
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (Capacity - (head - tail_cache_) <= reserve) {
        dropped_.fetch_add(1, std::memory_order_relaxed);  // a counter, no ordering needed
        return false;
      }
    }
    slots_[head & kMask] = item;
    head_.store(head + 1, std::memory_order_release);  // publishes the slot's contents to the consumer
    return true;
  }

  /// Consumer side. RT-safe.
  bool try_pop(T& out) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);  // only the consumer writes tail_
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);  // pairs with the producer's release
      if (tail == head_cache_) {
        return false;
      }
    }
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);  // hands the slot back to the producer
    return true;
  }

  /// Items waiting, as seen from either side (a snapshot). RT-safe.
  std::size_t size() const noexcept {
    return static_cast<std::size_t>(head_.load(std::memory_order_acquire) -
                                    tail_.load(std::memory_order_acquire));
  }

  /// Pushes refused because the queue was full. Any thread. RT-safe.
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint64_t kMask = Capacity - 1;
  static constexpr std::size_t kLine = 64;

  // Producer and consumer indices sit on their own cache lines so the two threads do not
  // false-share; each side keeps a private cache of the other's index to touch it rarely.
  alignas(kLine) std::atomic<std::uint64_t> head_{0};
  std::uint64_t tail_cache_{0};
  alignas(kLine) std::atomic<std::uint64_t> tail_{0};
  std::uint64_t head_cache_{0};
  alignas(kLine) std::atomic<std::uint64_t> dropped_{0};
  alignas(kLine) std::array<T, Capacity> slots_{};
};

}  // namespace motion::rt
