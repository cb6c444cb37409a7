#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "rt/latest_value.hpp"
#include "rt/spsc_queue.hpp"

namespace motion::rt {
namespace {

TEST(SpscQueue, FullQueueDropsAndCounts) {
  SpscQueue<int, 8> q;
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(q.try_push(i));
  EXPECT_FALSE(q.try_push(99));
  EXPECT_FALSE(q.try_push(100));
  EXPECT_EQ(q.dropped(), 2u);
  int v = -1;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(q.try_pop(v));
    EXPECT_EQ(v, i);  // FIFO, and nothing overwritten by the refused pushes
  }
  EXPECT_FALSE(q.try_pop(v));
}

TEST(SpscQueue, ReserveKeepsRoomForPriorityItems) {
  SpscQueue<int, 16> q;
  int pushed = 0;
  while (q.try_push(pushed, 4)) ++pushed;
  EXPECT_EQ(pushed, 12);          // ordinary items stop with 4 slots free
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.try_push(1000 + i, 0));  // faults still fit
  EXPECT_FALSE(q.try_push(2000, 0));
  EXPECT_EQ(q.dropped(), 2u);
}

struct Payload {
  std::uint64_t sequence;
  std::uint64_t check;  // derived from sequence: a torn read would break the relation
};

TEST(SpscQueue, TwoThreadStressKeepsOrderAndContent) {
  auto q = std::make_unique<SpscQueue<Payload, 1024>>();
  constexpr std::uint64_t kItems = 2'000'000;
  std::thread producer([&] {
    std::uint64_t next = 0;
    while (next < kItems) {
      if (q->try_push(Payload{next, next * 2654435761u ^ 0xABCDEF})) ++next;
    }
  });
  std::uint64_t expected = 0;
  Payload p{};
  while (expected < kItems) {
    if (q->try_pop(p)) {
      ASSERT_EQ(p.sequence, expected);
      ASSERT_EQ(p.check, p.sequence * 2654435761u ^ 0xABCDEF);
      ++expected;
    }
  }
  producer.join();
  EXPECT_FALSE(q->try_pop(p));
}

TEST(SpscQueue, ProducerThatNeverWaitsCountsEveryLoss) {
  auto q = std::make_unique<SpscQueue<std::uint64_t, 64>>();
  constexpr std::uint64_t kItems = 1'000'000;
  std::uint64_t accepted = 0;
  std::atomic<bool> done{false};
  std::uint64_t received = 0;
  std::thread consumer([&] {
    std::uint64_t v = 0, last = 0;
    bool first = true;
    while (!done.load(std::memory_order_acquire) || q->size() > 0) {
      if (q->try_pop(v)) {
        if (!first) {
          EXPECT_GT(v, last);  // losses leave gaps, never reorder
        }
        last = v;
        first = false;
        ++received;
      }
    }
  });
  for (std::uint64_t i = 0; i < kItems; ++i) accepted += q->try_push(i) ? 1 : 0;
  done.store(true, std::memory_order_release);
  consumer.join();
  EXPECT_EQ(accepted + q->dropped(), kItems);
  EXPECT_EQ(received, accepted);
}

struct Triple {
  std::uint64_t a, b, c;
};

TEST(LatestValue, ReaderNeverSeesATornValue) {
  LatestValue<Triple> box;
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> reads{0};
  std::uint64_t final_value = 0;
  // The writer keeps publishing until the reader has read often enough that the two really
  // overlapped (a loaded machine may otherwise run the whole writer before the reader starts).
  std::thread writer([&] {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::uint64_t i = 1;
    for (; i <= 500'000 || reads.load(std::memory_order_relaxed) < 100; ++i) {
      box.publish(Triple{i, i * 3, i * 7});
      if ((i & 0xFFFF) == 0 && std::chrono::steady_clock::now() > give_up) break;
    }
    final_value = i - 1;
    done.store(true, std::memory_order_release);
  });
  Triple t{};
  std::uint64_t last = 0;
  while (!done.load(std::memory_order_acquire)) {
    if (box.read(t)) {
      ASSERT_EQ(t.b, t.a * 3);
      ASSERT_EQ(t.c, t.a * 7);
      ASSERT_GT(t.a, last);  // newer each time
      last = t.a;
      reads.fetch_add(1, std::memory_order_relaxed);
    }
  }
  writer.join();
  if (box.read(t)) last = t.a;
  EXPECT_EQ(last, final_value);  // the final value is never lost
  EXPECT_GE(reads.load(), 100u) << "the reader never ran beside the writer";
}

}  // namespace
}  // namespace motion::rt
