#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rt/rt_setup.hpp"

namespace motion::daemon {

/// What the machine offers a real-time loop, read once at start. Plain values so the verdict
/// can be tested on any machine.
struct SystemFacts {
  bool preempt_rt = false;                      ///< /sys/kernel/realtime = 1 or PREEMPT_RT in uname -v
  std::string kernel_version;                   ///< uname -v
  std::optional<std::int64_t> rt_runtime_us;    ///< /proc/sys/kernel/sched_rt_runtime_us; -1 = no throttling
  std::optional<std::int64_t> rt_period_us;     ///< /proc/sys/kernel/sched_rt_period_us
  std::uint64_t memlock_limit = 0;              ///< RLIMIT_MEMLOCK soft limit, bytes (UINT64_MAX = infinity)
  std::string isolated_cpus;                    ///< /sys/devices/system/cpu/isolated, e.g. "1" or "2-3"
  bool mlockall_ok = false;                     ///< from the RT set-up report
  bool sched_fifo_ok = false;                   ///< from the RT set-up report
};

/// Reads the facts of this machine; `setup` is the RT set-up's reports (mlockall, SCHED_FIFO).
SystemFacts read_system_facts(const rt::RtReport& process, const rt::RtReport& thread);

struct SelfCheckItem {
  std::string name;
  bool ok = false;
  std::string detail;  ///< what was found
  std::string fix;     ///< how to get it, when not ok
};

struct SelfCheckSettings {
  int cpu = -1;              ///< rt.cpu; isolation is checked for this CPU (any, when -1)
  bool want_lock = true;     ///< rt.lock_memory
  bool want_fifo = true;     ///< rt.priority > 0
};

/// The verdict item by item: PREEMPT_RT, RT throttling, memlock limit, CPU isolation,
/// SCHED_FIFO, mlockall.
std::vector<SelfCheckItem> evaluate(const SystemFacts& facts, const SelfCheckSettings& settings);

/// True when `cpu` is in a kernel CPU list such as "1,3-5" (empty list: false).
bool cpu_in_list(const std::string& list, int cpu);

}  // namespace motion::daemon
