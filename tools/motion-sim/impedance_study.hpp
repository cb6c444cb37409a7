#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace motion::sim {

struct ImpedanceStudyOptions {
  std::string robots_dir;  ///< where ur5.urdf (the plant), ur5.yaml (the law's model) and delta3.yaml are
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

/// One robot's part of the study.
struct RobotImpedanceStudy {
  std::string robot;
  std::vector<ImpedanceRow> rows;           ///< the table: the law has the plant's exact model
  std::vector<ImpedanceRow> friction_rows;  ///< the same runs on a plant with unmodelled joint friction
  std::vector<std::string> target;          ///< the robot's target impedance, one line each
  // Computed from the runs, for the checks.
  double force_overshoot = 0.0;             ///< (peak − f_d)/(f_d − F at the switch)
  double unmeasured_frequency_rad_s = 0.0;  ///< free step without a sensor
  double arm_task_inertia_kg = 0.0;         ///< Λ_zz at the start (the law's model)
  double arm_frequency_rad_s = 0.0;         ///< √(K_d/Λ_zz): the arm's own task inertia along z
  double contact_pole_times_period = 0.0;   ///< √((K_d + k_env)/M_d)·T of the contact mode
  ContactTrace trace;
};

struct ImpedanceStudyResult {
  std::vector<RobotImpedanceStudy> robots;  ///< ur5, then delta3
  std::vector<std::string> setup;           ///< how the runs were made, one line each
};

/// The impedance study on the UR5-like arm and the delta-3: a free-space step, a contact with a
/// table without and then with the force loop; the law reads 17-bit encoders through a
/// velocity observer and a noisy, biased, tared force/torque sensor. The table's runs hand the
/// law the plant's exact model; the friction runs repeat them on a plant with joint friction
/// the law does not know. The delta's target takes the UR5's ωn and ζ, and the share of its own
/// task inertia that the UR5's M_d is of the UR5's. Throws std::runtime_error if a run cannot be
/// set up (a robot file missing, a force target refused).
ImpedanceStudyResult run_impedance_study(const ImpedanceStudyOptions& options);

}  // namespace motion::sim
