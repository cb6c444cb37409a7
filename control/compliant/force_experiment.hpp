#pragma once

#include <vector>

#include "control/compliant/compliant_scenario.hpp"
#include "control/compliant/pose_force_law.hpp"

namespace motion::control {

/// The contact experiment: the tool starts at rest `table_gap_m` above the table, the pose-based
/// force law (z force-controlled, x and y held) approaches at its rate limit and presses with
/// f_d; the position levels below get x_d directly (no preview: the law's output is not known
/// ahead). Judged by the true contact force.
struct ForceExperimentConfig {
  double desired_force_n = 40.0;   ///< f_d along +z on the tool (the table pushes up)
  double duration_s = 2.5;         ///< approach and contact phase
  double settle_window_s = 0.2;    ///< the end of the contact phase, averaged for the settling error
  double tare_s = 0.2;             ///< at rest before the approach, averaged to tare the sensor
  PoseForceLawConfig law;          ///< its tool inertia and compliances are the identified/calibrated ones
  std::uint64_t seed = 1;
};

struct ForceSample {
  double t_s;
  double force_n;          ///< true contact force along z
  double sensed_force_n;   ///< f̂_z
  double arm_z_m;
  double command_z_m;
};

struct ForceExperimentResult {
  double settling_error_pct = 0.0;  ///< |mean f − f_d| / f_d over the settle window
  double overshoot_pct = 0.0;       ///< (max f − f_d) / f_d after first contact, ≥ 0
  double contact_time_s = -1.0;     ///< first contact (−1: never touched)
  double mean_force_n = 0.0;        ///< over the settle window
  std::vector<ForceSample> trace;
};

/// Runs it on the scenario's cell with a table. Set-up and simulation code.
ForceExperimentResult run_force_experiment(const CompliantScenario& scenario, const ForceExperimentConfig& config);
/// Runs it on any cell, reset at rest at its start above its table. Set-up and simulation code.
ForceExperimentResult run_force_experiment(CompliantCell& robot, const ForceExperimentConfig& config);

/// The table `gap_m` below a TCP at `tcp_m`, facing up: its damping `damping_ratio` of a tool of
/// `tool_mass_kg` on its spring.
ContactPlaneParams table_below(const Vec3& tcp_m, double gap_m, double stiffness_n_m, double damping_ratio,
                               double friction, double tool_mass_kg);

/// The approach speed at which the tool's impact on an object of stiffness k (believed) peaks
/// at a fraction `fraction` of f_d: an undamped mass m arriving at v on a spring k peaks at
/// v √(k m), so v = fraction f_d / √(k m).
double approach_speed(double desired_force_n, double fraction, double stiffness_n_m, double mass_kg);

}  // namespace motion::control
