#pragma once

// The study's scenario at one stiffness, for the tests that run it.
#include "control/flexible/flexible_scenario.hpp"

namespace motion::control {

inline constexpr LawKind kFiveLaws[] = {LawKind::kSgc, LawKind::kSpm, LawKind::kPba, LawKind::kBcd, LawKind::kEgc};

inline ScenarioResult run(LawKind law, double k) {
  ScenarioConfig cfg;
  cfg.stiffness_nm_per_rad = k;
  return run_scenario(law, cfg);
}

}  // namespace motion::control
