#pragma once

#include <cstdint>

#include "control/identification/base_parameters.hpp"
#include "control/identification/fourier_excitation.hpp"

namespace motion::ident {

/// What the excitation must stay within, per joint. The position range is where the robot may
/// go: its joint limits, or tighter self-collision-free bounds.
struct ExcitationLimits {
  control::JointVector position_min_rad;
  control::JointVector position_max_rad;
  control::JointVector velocity_rad_s;
  control::JointVector acceleration_rad_s2;
};

struct ExcitationOptions {
  double period_s = 10.0;
  int harmonics = 5;
  int condition_samples = 100;  ///< states per period in the condition number
  int check_samples = 2000;     ///< states per period where the limits are checked
  double margin = 0.9;          ///< the excitation uses this fraction of every limit
  int iterations = 1500;        ///< evaluations of the (1+1) evolution strategy
  int initial_candidates = 40;  ///< random starts, the best of which is refined
  std::uint64_t seed = 1;
};

struct ExcitationDesign {
  FourierExcitation excitation;
  double condition_number = 0.0;  ///< of the column-scaled base regressor over one period
  int evaluations = 0;
};

/// The condition number of the base regressor stacked over `samples` states of one period, its
/// columns scaled to unit norm (so it does not depend on the units of π); infinite if rank
/// deficient.
double excitation_condition(ChainRegressor& regressor, const BaseParameters& base, const FourierExcitation& excitation,
                            int samples);

/// Scales each joint's harmonics and sets its offset so that the excitation spans `margin` of
/// the tightest of its limits (position range, velocity, acceleration), checked on `samples`
/// states per period. Returns false if a joint does not move at all.
bool fit_to_limits(FourierExcitation& excitation, const ExcitationLimits& limits, double margin, int samples);

/// A Fourier excitation at rest at the start of each period, within the limits, whose base
/// regressor is as well conditioned as a seeded (1+1) evolution strategy with the 1/5 success
/// rule finds: deterministic for a seed. Throws std::invalid_argument for inconsistent limits.
ExcitationDesign design_excitation(ChainRegressor& regressor, const BaseParameters& base, const ExcitationLimits& limits,
                                   const ExcitationOptions& options);

}  // namespace motion::ident
