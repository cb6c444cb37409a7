#pragma once

#include <csignal>

namespace motion::tools {

/// While it lives, SIGINT and SIGTERM do not end the process: they set a flag that the tool's
/// loop polls, so Ctrl-C, or a supervisor's SIGTERM, ends it in order (motionctl record still
/// writes what it has; the simulators write their logs). Interrupted system calls restart, as
/// with std::signal; a poll or wait returns early. The handlers it replaced are restored when
/// it goes. One at a time.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// True once SIGINT or SIGTERM has arrived.
  bool requested() const noexcept;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace motion::tools
