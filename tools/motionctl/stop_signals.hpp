#pragma once

#include <csignal>

namespace motion::motionctl {

/// While it lives, SIGINT and SIGTERM do not end the process: they set a flag that a long
/// command (record) polls, so Ctrl-C, or a supervisor's SIGTERM, ends it early and what it has
/// gathered is still written. The handlers it replaced are restored when it goes. One at a time.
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

}  // namespace motion::motionctl
