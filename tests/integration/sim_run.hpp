#pragma once

// A config's motion cycle run on the simulated clock, and what came of it: the faults it raised
// and each axis's RMS tracking error in its first group.

#include <vector>

#include "config/config.hpp"
#include "daemon/assembly/assembly.hpp"
#include "rt/clock.hpp"

namespace motion::test {

struct SimRun {
  int faults = 0;
  int following_error_faults = 0;
  int first_fault_axis = -1;
  std::vector<double> rms_rad;  ///< per axis of the first group
};

inline SimRun run_on_sim_clock(const config::Config& cfg, double seconds) {
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, seconds), *cycle);
  loop.run();
  SimRun r;
  rt::Event e;
  while (cycle->events().pop(e)) {
    if (e.severity != rt::Severity::kFault) continue;
    ++r.faults;
    if (e.code == rt::EventCode::kFollowingError) ++r.following_error_faults;
    if (r.first_fault_axis < 0) r.first_fault_axis = e.axis;
  }
  for (std::size_t i = 0; i < cfg.groups[0].axes.size(); ++i) r.rms_rad.push_back(cycle->group(0).rms_error(i));
  return r;
}

}  // namespace motion::test
