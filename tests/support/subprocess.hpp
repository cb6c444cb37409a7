#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace motion::test {

struct ProcessResult {
  int exit_code = -1;  ///< exit status, or 128 + signal
  std::string output;  ///< stdout and stderr together
};

/// Runs `path args...` to completion; if `term_after_ms` > 0, sends SIGTERM after that long.
ProcessResult run_process(const std::string& path, const std::vector<std::string>& args, int term_after_ms = 0);

/// A process running in the background, its output going to `log_path`.
class BackgroundProcess {
 public:
  BackgroundProcess(const std::string& path, const std::vector<std::string>& args, const std::string& log_path);
  ~BackgroundProcess();  ///< SIGKILL if still running
  BackgroundProcess(const BackgroundProcess&) = delete;
  BackgroundProcess& operator=(const BackgroundProcess&) = delete;
  /// Sends SIGTERM and waits at most `grace`; returns the exit code (128 + signal if killed), or
  /// kHung after a SIGKILL when the process did not exit in time (a shutdown that hangs fails
  /// its test with the process's log instead of stalling the whole run).
  static constexpr int kHung = -2;
  int terminate(std::chrono::milliseconds grace = std::chrono::seconds(20));
  /// Waits at most `timeout` for the process to exit by itself; its exit code, or kHung after a
  /// SIGKILL.
  int wait(std::chrono::milliseconds timeout = std::chrono::seconds(20));

 private:
  pid_t pid_ = -1;
};

}  // namespace motion::test
