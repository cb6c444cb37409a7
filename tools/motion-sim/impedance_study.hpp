#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace motion::sim {

struct ImpedanceStudyOptions {
  std::string robots_dir;  ///< where ur5.urdf (the plant) and ur5.yaml (the law's model) are
  std::uint64_t seed = 1;  ///< of the force/torque sensor's noise
  bool record = false;     ///< keep the contact run's time series
};

/// One line of the study's table.
struct ImpedanceRow {
  std::string robot, test, quantity;
  double target = 0.0;
  double measured = 0.0;
};

/// The contact run over time, for the plot.
struct ContactTrace {
  std::vector<double> t_s, force_n, sensed_n, target_n, penetration_mm;
};

struct ImpedanceStudyResult {
  std::vector<ImpedanceRow> rows;           ///< the table: the law has the plant's exact model
  std::vector<ImpedanceRow> friction_rows;  ///< the same runs on a plant with unmodelled joint friction
  std::vector<std::string> setup;  ///< how the runs were made, one line each
  // Computed from the runs, for the checks.
  double force_overshoot = 0.0;          ///< (peak − f_d)/(f_d − F at the switch)
  double unmeasured_frequency_rad_s = 0.0;  ///< free step without a sensor
  double arm_frequency_rad_s = 0.0;      ///< √(K_d/Λ_zz): the arm's own task inertia along z
  double contact_pole_times_period = 0.0;  ///< √((K_d + k_env)/M_d)·T of the contact mode
  ContactTrace trace;
};

/// The impedance study on the UR5-like arm: a free-space step, a contact with a table without
/// and then with the force loop; the law reads 17-bit encoders through a velocity observer and
/// a noisy, biased, tared force/torque sensor. The table's runs hand the law the plant's exact
/// model (ur5.yaml for ur5.urdf); the friction runs repeat them on a plant with joint friction
/// the law does not know. Throws std::runtime_error if a run cannot be set up (a robot file
/// missing, a force target refused).
ImpedanceStudyResult run_ur5_impedance_study(const ImpedanceStudyOptions& options);

}  // namespace motion::sim
