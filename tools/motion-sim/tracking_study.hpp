#pragma once

#include <string>
#include <vector>

#include "control/types.hpp"

namespace motion::sim {

/// The delta report's comparison, on the foundation's 2-link arm: four laws under five
/// conditions, each run on the same trajectory and the same noise sequence.
struct TrackingOptions {
  double duration_s = 12.0;
  double period_s = 1e-3;
  int substeps = 4;
  unsigned long seed = 1;
  bool record = false;  ///< keep the time series (for plots)
};

struct TrackingRun {
  std::string law;
  std::string condition;
  std::vector<double> mse_rad2;      ///< per joint, over the whole run
  std::vector<double> max_tau_nm;    ///< per joint
  std::vector<double> max_tau_settled_nm;  ///< per joint, after the first second (start transient excluded)
  bool finite = true;                ///< false if the run diverged
  std::vector<double> estimate;      ///< adaptive: π̂ at the end (scale ×2, bias ×2, coupling); else empty
  // Time series when recorded: t, then per joint reference and actual position.
  std::vector<double> t_s;
  std::vector<std::vector<double>> reference, actual;
};

/// The uncertainty class the robust law is designed for, and its ρ = ‖(b_max, κ_max)‖ in the
/// robust regressor's parameters (bias per joint, joint 1 → 2 velocity coupling).
struct UncertaintyClass {
  std::vector<double> bias_max_nm;  ///< per joint: a stated fraction of the torque limit
  double coupling_max_nm_s = 0.0;   ///< N m s/rad
  double rho = 0.0;
};
const UncertaintyClass& robust_uncertainty_class();
std::string robust_uncertainty_description();

const std::vector<std::string>& tracking_laws();
const std::vector<std::string>& tracking_conditions();
/// One-line description of the trajectory, for the output header.
std::string tracking_trajectory_description();
/// One-line description of a condition.
std::string tracking_condition_description(const std::string& condition);

/// Runs one law under one condition. Throws std::invalid_argument for unknown names.
TrackingRun run_tracking(const std::string& law, const std::string& condition, const TrackingOptions& options);

}  // namespace motion::sim
