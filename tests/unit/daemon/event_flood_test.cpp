// docs/faults.md row 17: an event storm never blocks the RT side, faults keep their reserved room,
// and the sequence numbers the reader sees have no gaps.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "daemon/event_queue.hpp"

namespace motion::daemon {
namespace {

using rt::EventCode;
using rt::Severity;

TEST(EventFlood, WarningsStopShortOfTheFaultReserve) {
  EventQueue q;
  for (int i = 0; i < 10000; ++i) q.post(Severity::kWarning, EventCode::kOverrun, -1, i);
  const std::size_t warnings_room = EventQueue::kCapacity - EventQueue::kFaultReserve;
  EXPECT_EQ(q.dropped(), 10000u - warnings_room);
  for (std::size_t i = 0; i < EventQueue::kFaultReserve; ++i) q.post(Severity::kFault, EventCode::kDriveFault, 0);
  EXPECT_EQ(q.dropped(), 10000u - warnings_room);  // every fault got in
  rt::Event e;
  std::uint64_t expected = 1;
  std::size_t faults = 0;
  while (q.pop(e)) {
    EXPECT_EQ(e.sequence, expected++);  // gap-free: refused events take no number
    faults += e.severity == Severity::kFault;
  }
  EXPECT_EQ(faults, EventQueue::kFaultReserve);
}

TEST(EventFlood, ConcurrentStormWithASlowReaderStaysGapFreeAndNeverBlocks) {
  EventQueue q;
  std::atomic<bool> done{false};
  std::uint64_t posted = 0;
  std::thread rt_side([&] {
    for (int i = 0; i < 200000; ++i) {
      q.post(i % 1000 == 0 ? Severity::kFault : Severity::kWarning, EventCode::kOverrun, -1);
      ++posted;
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t expected = 1;
  std::uint64_t received = 0;
  rt::Event e;
  while (!done.load(std::memory_order_acquire)) {
    if (!q.pop(e)) {
      std::this_thread::yield();
      continue;
    }
    ASSERT_EQ(e.sequence, expected++);
    ++received;
    if (received % 64 == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));  // a slow logger
  }
  rt_side.join();
  while (q.pop(e)) {
    ASSERT_EQ(e.sequence, expected++);
    ++received;
  }
  EXPECT_EQ(posted, 200000u);
  EXPECT_EQ(received + q.dropped(), 200000u);  // every event either arrived or was counted
}

}  // namespace
}  // namespace motion::daemon
