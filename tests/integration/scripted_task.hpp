#pragma once
// The real cycle of motiond on simulated time with a script of commands: what an operator
// would send, applied at given cycles, with every sample and event kept for the checks.
#include <cstdint>
#include <utility>
#include <vector>

#include "daemon/cycle/motion_cycle.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::test {

class ScriptedTask final : public rt::CycleTask {
 public:
  explicit ScriptedTask(daemon::MotionCycle& cycle) : cycle_(cycle) {}
  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept override {
    for (const auto& [at, command] : script) {
      if (at == t.cycle) cycle_.commands().try_push(command);
    }
    const bool more = cycle_.run_cycle(t, phases);
    daemon::CycleSample s;
    while (cycle_.samples().try_pop(s)) samples.push_back(s);
    rt::Event e;
    while (cycle_.events().pop(e)) events.push_back(e);
    return more && t.cycle < last_cycle;
  }
  std::vector<std::pair<std::uint64_t, daemon::GroupCommand>> script;
  std::vector<daemon::CycleSample> samples;
  std::vector<rt::Event> events;
  std::uint64_t last_cycle = 1500;

 private:
  daemon::MotionCycle& cycle_;
};

}  // namespace motion::test
