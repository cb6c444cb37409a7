#pragma once

#include <atomic>
#include <cstdint>
#include <type_traits>

namespace motion::rt {

/// A triple buffer: one writer publishes whole values, one reader takes the newest whole value.
/// Neither side ever waits; the reader may skip values, never sees a torn one.
/// Used for parameter sets (non-RT → RT) and statistics snapshots (RT → non-RT).
template <typename T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "values cross threads by copy");

 public:
  /// Writer side: the slot to fill, then `publish()`. RT-safe.
  T& write_slot() noexcept { return buffers_[write_]; }

  /// Writer side: makes the filled slot the newest. RT-safe.
  void publish() noexcept {
    // acq_rel: release our writes to the slot; acquire the slot the reader gave back.
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh),
                                              std::memory_order_acq_rel);
    write_ = old & kIndex;
  }

  /// Writer side: copies and publishes. RT-safe.
  void publish(const T& value) noexcept {
    write_slot() = value;
    publish();
  }

  /// Reader side: true and a new value when one was published since the last read. RT-safe.
  bool read(T& out) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) {
      return false;
    }
    // acq_rel: acquire the writer's slot contents; release our old slot back to the writer.
    const std::uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = old & kIndex;
    out = buffers_[read_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  T buffers_[3]{};
  std::uint8_t write_ = 0;  // owned by the writer
  std::uint8_t read_ = 1;   // owned by the reader
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace motion::rt
