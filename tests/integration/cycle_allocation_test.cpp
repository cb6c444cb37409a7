// FAULTS.md row 15: the whole cycle (simulated bus, safety, trajectory, law, limits, rings)
// runs 10⁶ cycles on simulated time with zero heap allocations, counted by the trap. A
// sanitizer build, whose runtime costs tens of times more per cycle, runs 10⁵.
#include <gtest/gtest.h>

#include <cmath>

#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "rt/clock.hpp"
#include "rt/sanitizer.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion {
namespace {

constexpr std::uint64_t kCycles = (MOTION_ASAN || MOTION_TSAN) ? 100'000 : 1'000'000;

TEST(CycleAllocation, LongRunWithoutHeapUse) {
  const config::Config cfg = config::load_embedded_default();
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  rt::SimClock clock;
  rt::LoopConfig loop_cfg = daemon::loop_config(cfg, 0.0);
  loop_cfg.shutdown_after_cycles = kCycles;
  rt::CycleLoop loop(clock, loop_cfg, *cycle);

  std::uint64_t allocations = 0;
  {
    test::AllocTrapScope trap;
    loop.run();
    allocations = test::alloc_trap_count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GE(loop.stats().cycles, kCycles);
  // The run was real work: the group tracked its program and finished its clean stop.
  EXPECT_EQ(cycle->group(0).state(), daemon::GroupState::kFinished);
  for (std::size_t i = 0; i < 2; ++i) {
    const double rms = cycle->group(0).rms_error(i);
    EXPECT_TRUE(std::isfinite(rms));
    EXPECT_GT(rms, 0.0);
  }
  EXPECT_GT(cycle->samples().dropped(), 0u);  // nobody drained the ring: it dropped, it did not grow
}

TEST(AllocTrap, CountsAllocationsOfTheArmedThread) {
  test::arm_alloc_trap();
  // The escapes keep the compiler from eliding the pairs (it may, for new/delete and malloc/free).
  auto* p = new int(3);
  asm volatile("" : : "r"(p) : "memory");
  delete p;
  void* m = std::malloc(16);
  asm volatile("" : : "r"(m) : "memory");
  std::free(m);
  EXPECT_EQ(test::disarm_alloc_trap(), 2u);
}

}  // namespace
}  // namespace motion
