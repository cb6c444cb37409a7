// The RT self-check's verdict from given machine facts, and the kernel CPU-list parser.
#include <gtest/gtest.h>

#include <limits>

#include "daemon/service/rt_self_check.hpp"

namespace motion::daemon {
namespace {

SystemFacts good_machine() {
  SystemFacts f;
  f.preempt_rt = true;
  f.kernel_version = "#1 SMP PREEMPT_RT";
  f.rt_runtime_us = -1;
  f.rt_period_us = 1'000'000;
  f.memlock_limit = std::numeric_limits<std::uint64_t>::max();
  f.isolated_cpus = "1";
  f.mlockall_ok = true;
  f.sched_fifo_ok = true;
  return f;
}

const SelfCheckItem& item(const std::vector<SelfCheckItem>& items, const std::string& name) {
  for (const auto& i : items) {
    if (i.name == name) return i;
  }
  throw std::runtime_error("no item " + name);
}

TEST(RtSelfCheck, AReadyMachinePassesEveryItem) {
  const auto items = evaluate(good_machine(), {1, true, true});
  ASSERT_EQ(items.size(), 6u);
  for (const auto& i : items) EXPECT_TRUE(i.ok) << i.name << ": " << i.detail;
}

TEST(RtSelfCheck, EachMissingPieceIsNamedWithItsFix) {
  struct Case {
    const char* name;
    void (*spoil)(SystemFacts&);
    const char* fix_mentions;
  };
  const Case cases[] = {
      {"PREEMPT_RT", [](SystemFacts& f) { f.preempt_rt = false; }, "PREEMPT_RT"},
      {"RT throttling", [](SystemFacts& f) { f.rt_runtime_us = 950000; }, "sched_rt_runtime_us=-1"},
      {"memlock limit", [](SystemFacts& f) { f.memlock_limit = 8u << 20; f.mlockall_ok = false; }, "LimitMEMLOCK"},
      {"CPU isolation", [](SystemFacts& f) { f.isolated_cpus = ""; }, "isolcpus"},
      {"SCHED_FIFO", [](SystemFacts& f) { f.sched_fifo_ok = false; }, "CAP_SYS_NICE"},
      {"mlockall", [](SystemFacts& f) { f.mlockall_ok = false; }, "CAP_IPC_LOCK"},
  };
  for (const auto& c : cases) {
    SystemFacts f = good_machine();
    c.spoil(f);
    const auto items = evaluate(f, {1, true, true});
    const auto& bad = item(items, c.name);
    EXPECT_FALSE(bad.ok) << c.name;
    EXPECT_NE(bad.fix.find(c.fix_mentions), std::string::npos) << bad.fix;
  }
}

TEST(RtSelfCheck, IsolationMustCoverTheConfiguredCpu) {
  SystemFacts f = good_machine();
  f.isolated_cpus = "2-3";
  EXPECT_FALSE(item(evaluate(f, {1, true, true}), "CPU isolation").ok);
  EXPECT_TRUE(item(evaluate(f, {3, true, true}), "CPU isolation").ok);
  EXPECT_TRUE(item(evaluate(f, {-1, true, true}), "CPU isolation").ok);  // unpinned: any isolated CPU
}

TEST(RtSelfCheck, StepsNotAskedForAreNotRequired) {
  SystemFacts f = good_machine();
  f.sched_fifo_ok = false;
  f.mlockall_ok = false;
  f.memlock_limit = 64 * 1024;
  const auto items = evaluate(f, {1, false, false});
  EXPECT_TRUE(item(items, "SCHED_FIFO").ok);
  EXPECT_TRUE(item(items, "mlockall").ok);
  EXPECT_TRUE(item(items, "memlock limit").ok);
}

TEST(RtSelfCheck, CpuLists) {
  EXPECT_TRUE(cpu_in_list("1", 1));
  EXPECT_FALSE(cpu_in_list("1", 0));
  EXPECT_TRUE(cpu_in_list("0,2-4,7", 3));
  EXPECT_TRUE(cpu_in_list("0,2-4,7", 7));
  EXPECT_FALSE(cpu_in_list("0,2-4,7", 5));
  EXPECT_FALSE(cpu_in_list("", 0));
  EXPECT_FALSE(cpu_in_list("", -1));
  EXPECT_FALSE(cpu_in_list("garbage", 1));
}

}  // namespace
}  // namespace motion::daemon
