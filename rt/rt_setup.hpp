#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace motion::rt {

/// How the RT thread and the process should be set up. Not RT-safe (set-up only).
struct RtSettings {
  bool lock_memory = true;                     ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  int priority = 80;                           ///< SCHED_FIFO priority, 1..99; 0 keeps SCHED_OTHER
  int cpu = -1;                                ///< pin the RT thread to this CPU; -1 leaves it free
  std::size_t stack_prefault_bytes = 512 * 1024;  ///< stack touched up front so it never faults
};

/// One set-up step and what happened, reported honestly to the operator.
struct RtStep {
  std::string name;
  bool ok = false;
  std::string detail;  ///< what was done, or why it was refused and how to fix it
};

struct RtReport {
  std::vector<RtStep> steps;
  bool all_ok() const;
  /// The steps that failed, joined for a message.
  std::string failures() const;
};

/// Process-wide: lock memory and stop glibc from returning heap to the kernel (so pages stay
/// resident). Call once, before the RT thread starts.
RtReport prepare_process(const RtSettings& settings);

/// Applies scheduling, affinity and stack prefault to the calling thread (the RT thread).
RtReport prepare_current_thread(const RtSettings& settings);

}  // namespace motion::rt
