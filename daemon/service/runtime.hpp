#pragma once

#include <string>

#include "config/config.hpp"

namespace motion::daemon {

struct RunOptions {
  double duration_s = 0.0;  ///< > 0: clean stop after this long (on the loop's clock)
  std::string stats_json;   ///< write the summary as JSON here when non-empty
};

/// Runs motiond on a validated config: RT set-up, buses, the loop thread, the supervisor,
/// signals (SIGINT/SIGTERM: clean stop; a second one: immediate stop), the exit summary.
/// Returns the process exit code: 0 after a clean stop, 1 when start-up failed.
int run_daemon(const config::Config& config, const RunOptions& options);

}  // namespace motion::daemon
