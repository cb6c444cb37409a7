#include "daemon/service/rt_self_check.hpp"

#include <sys/resource.h>
#include <sys/utsname.h>

#include <fstream>
#include <limits>
#include <sstream>

namespace motion::daemon {
namespace {

std::string read_line(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::optional<std::int64_t> read_int(const char* path) {
  std::ifstream in(path);
  std::int64_t v = 0;
  if (in >> v) return v;
  return std::nullopt;
}

bool step_ok(const rt::RtReport& report, const std::string& name) {
  for (const auto& s : report.steps) {
    if (s.name == name) return s.ok;
  }
  return false;
}

std::string bytes_text(std::uint64_t b) {
  if (b == std::numeric_limits<std::uint64_t>::max()) return "unlimited";
  return std::to_string(b / 1024) + " KiB";
}

}  // namespace

SystemFacts read_system_facts(const rt::RtReport& process, const rt::RtReport& thread) {
  SystemFacts f;
  utsname u{};
  if (uname(&u) == 0) f.kernel_version = u.version;
  f.preempt_rt = read_line("/sys/kernel/realtime") == "1" || f.kernel_version.find("PREEMPT_RT") != std::string::npos;
  f.rt_runtime_us = read_int("/proc/sys/kernel/sched_rt_runtime_us");
  f.rt_period_us = read_int("/proc/sys/kernel/sched_rt_period_us");
  rlimit lim{};
  if (getrlimit(RLIMIT_MEMLOCK, &lim) == 0) {
    f.memlock_limit = lim.rlim_cur == RLIM_INFINITY ? std::numeric_limits<std::uint64_t>::max() : lim.rlim_cur;
  }
  f.isolated_cpus = read_line("/sys/devices/system/cpu/isolated");
  f.mlockall_ok = step_ok(process, "mlockall");
  f.sched_fifo_ok = step_ok(thread, "SCHED_FIFO");
  return f;
}

bool cpu_in_list(const std::string& list, int cpu) {
  std::stringstream in(list);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (part.empty()) continue;
    const auto dash = part.find('-');
    try {
      const int lo = std::stoi(part.substr(0, dash));
      const int hi = dash == std::string::npos ? lo : std::stoi(part.substr(dash + 1));
      if (cpu < 0 || (cpu >= lo && cpu <= hi)) return true;
    } catch (const std::exception&) {
      return false;  // not a CPU list
    }
  }
  return false;
}

std::vector<SelfCheckItem> evaluate(const SystemFacts& f, const SelfCheckSettings& s) {
  std::vector<SelfCheckItem> items;
  items.push_back({"PREEMPT_RT", f.preempt_rt, f.preempt_rt ? "PREEMPT_RT kernel" : "not a PREEMPT_RT kernel (" + f.kernel_version + ")",
                   "boot a PREEMPT_RT kernel (Debian: linux-image-rt-amd64)"});

  const bool unthrottled = f.rt_runtime_us && *f.rt_runtime_us < 0;
  std::string throttle = !f.rt_runtime_us ? "sched_rt_runtime_us unreadable"
                         : unthrottled    ? "RT throttling off (sched_rt_runtime_us = -1)"
                                          : "RT throttling on: " + std::to_string(*f.rt_runtime_us) + " us of every " +
                                             std::to_string(f.rt_period_us.value_or(0)) + " us";
  items.push_back({"RT throttling", unthrottled, throttle,
                   "sysctl -w kernel.sched_rt_runtime_us=-1 (persist in /etc/sysctl.d/), so the loop is never "
                   "paused for the rest of the period"});

  const bool mem_ok = !s.want_lock || f.memlock_limit == std::numeric_limits<std::uint64_t>::max() || f.mlockall_ok;
  items.push_back({"memlock limit", mem_ok, "RLIMIT_MEMLOCK " + bytes_text(f.memlock_limit),
                   "LimitMEMLOCK=infinity in the unit (ulimit -l unlimited in a shell), or CAP_IPC_LOCK"});

  const bool isolated = cpu_in_list(f.isolated_cpus, s.cpu);
  items.push_back({"CPU isolation", isolated,
                   f.isolated_cpus.empty() ? "no isolated CPUs"
                                           : "isolated CPUs " + f.isolated_cpus +
                                                 (s.cpu >= 0 ? ", rt.cpu " + std::to_string(s.cpu) : std::string{}),
                   "boot with isolcpus=N nohz_full=N rcu_nocbs=N and set rt.cpu: N (and CPUAffinity in a drop-in)"});

  const bool fifo = !s.want_fifo || f.sched_fifo_ok;
  items.push_back({"SCHED_FIFO", fifo, !s.want_fifo ? "not requested (rt.priority: 0)" : f.sched_fifo_ok ? "granted" : "refused",
                   "run as root or grant CAP_SYS_NICE with LimitRTPRIO=99 (the unit does), and set rt.priority > 0"});

  const bool lock = !s.want_lock || f.mlockall_ok;
  items.push_back({"mlockall", lock, !s.want_lock ? "not requested (rt.lock_memory: false)" : f.mlockall_ok ? "memory locked" : "refused",
                   "grant CAP_IPC_LOCK or LimitMEMLOCK=infinity, and set rt.lock_memory: true"});
  return items;
}

}  // namespace motion::daemon
