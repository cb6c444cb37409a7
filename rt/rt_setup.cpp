#include "rt/rt_setup.hpp"

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace motion::rt {
namespace {

// Sanitizer runtimes map terabytes of shadow memory; mlockall(MCL_FUTURE) there would try to
// lock it all, so sanitizer builds skip memory locking and say so.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitizerBuild = true;
#else
constexpr bool kSanitizerBuild = false;
#endif
#else
constexpr bool kSanitizerBuild = false;
#endif

std::string errno_text(int err) { return std::string(std::strerror(err)); }

// Touches `bytes` of stack below the caller so those pages are mapped (and locked) before the
// loop runs; the volatile writes keep the compiler from dropping the array.
[[gnu::noinline]] void prefault_stack(std::size_t bytes) {
  constexpr std::size_t kChunk = 64 * 1024;
  unsigned char chunk[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 4096) {
    chunk[i] = 0;
  }
  asm volatile("" : : "r"(chunk) : "memory");  // the writes must happen; nothing reads them
  if (bytes > kChunk) {
    prefault_stack(bytes - kChunk);
  }
}

}  // namespace

bool RtReport::all_ok() const {
  for (const auto& s : steps) {
    if (!s.ok) return false;
  }
  return true;
}

std::string RtReport::failures() const {
  std::string out;
  for (const auto& s : steps) {
    if (s.ok) continue;
    if (!out.empty()) out += "; ";
    out += s.name + ": " + s.detail;
  }
  return out;
}

RtReport prepare_process(const RtSettings& settings) {
  RtReport report;
  if (settings.lock_memory && kSanitizerBuild) {
    report.steps.push_back({"mlockall", true, "skipped (sanitizer build: shadow memory cannot be locked)"});
  } else if (settings.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report.steps.push_back({"mlockall", true, "current and future pages locked"});
    } else {
      const int err = errno;
      report.steps.push_back({"mlockall", false,
                              errno_text(err) + " (raise LimitMEMLOCK / ulimit -l, or grant CAP_IPC_LOCK)"});
    }
    // Keep freed heap and never serve malloc from fresh mmap, so nothing faults after start.
    const bool trim = mallopt(M_TRIM_THRESHOLD, -1) == 1 && mallopt(M_MMAP_MAX, 0) == 1;
    report.steps.push_back({"malloc pinning", trim, trim ? "heap trimming and mmap allocation off"
                                                         : "mallopt refused"});
  } else {
    report.steps.push_back({"mlockall", true, "skipped (rt.lock_memory: false)"});
  }
  return report;
}

RtReport prepare_current_thread(const RtSettings& settings) {
  RtReport report;
  if (settings.priority > 0) {
    sched_param param{};
    param.sched_priority = settings.priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (err == 0) {
      report.steps.push_back({"SCHED_FIFO", true, "priority " + std::to_string(settings.priority)});
    } else {
      report.steps.push_back({"SCHED_FIFO", false,
                              errno_text(err) + " (run as root, grant CAP_SYS_NICE, or raise LimitRTPRIO)"});
    }
  } else {
    report.steps.push_back({"SCHED_FIFO", true, "skipped (rt.priority: 0, SCHED_OTHER)"});
  }

  if (settings.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<unsigned>(settings.cpu), &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (err == 0) {
      report.steps.push_back({"CPU affinity", true, "pinned to CPU " + std::to_string(settings.cpu)});
    } else {
      report.steps.push_back({"CPU affinity", false,
                              "CPU " + std::to_string(settings.cpu) + ": " + errno_text(err) +
                                  " (the CPU must exist and be allowed by the cgroup)"});
    }
  } else {
    report.steps.push_back({"CPU affinity", true, "not pinned (rt.cpu: -1)"});
  }

  prefault_stack(settings.stack_prefault_bytes);
  report.steps.push_back(
      {"stack prefault", true, std::to_string(settings.stack_prefault_bytes / 1024) + " KiB touched"});
  return report;
}

}  // namespace motion::rt
