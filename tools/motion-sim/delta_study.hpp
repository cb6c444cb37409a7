#pragma once

#include <string>
#include <vector>

#include "control/models/delta3_robot.hpp"

namespace motion::sim {

/// The delta report's study on the delta-3 itself: PID, computed torque, robust and adaptive
/// CTC tracing the report's circle, the plant the rigid model (b) with friction, each law
/// given a stated model of it (see delta_condition_description()).
struct DeltaOptions {
  double duration_s = 10.0;  ///< the report's 10 s
  double period_s = 1e-3;
  int substeps = 4;
  unsigned long seed = 1;
  double settle_s = 2.0;     ///< path errors and the robust bound are taken after this
  bool record = false;       ///< keep the time series (for plots)
};

struct DeltaRun {
  std::string law;
  std::string condition;
  std::vector<double> mse_rad2;  ///< per joint, over the whole run
  double path_rms_mm = 0.0;      ///< |FK(θ) − x_d| after settle_s
  double path_max_mm = 0.0;
  double max_error_settled_rad = 0.0;  ///< max over joints and t ≥ settle_s of |θ_d − θ|
  /// Robust law only: the ultimate bound √κ(M) sup‖d‖ / (K Λ) of its error, d computed along
  /// the run from the plant's own dynamics (NaN for the other laws).
  double ultimate_bound_rad = 0.0;
  bool finite = true;
  // Time series when recorded (every 10th cycle): t, desired and actual platform position (m).
  std::vector<double> t_s;
  std::vector<double> desired_m[3], actual_m[3];
};

const std::vector<std::string>& delta_laws();
const std::vector<std::string>& delta_conditions();
std::string delta_trajectory_description();
std::string delta_condition_description(const std::string& condition);
/// How each law's gains and bounds follow from the stated rules, with the computed numbers.
std::string delta_design_description(const control::Delta3Robot& robot, const DeltaOptions& options);

/// Runs one law under one condition on `robot` (the plant). Throws std::invalid_argument for
/// unknown names, and if the report's circle is refused by the robot's kinematics.
DeltaRun run_delta(const control::Delta3Robot& robot, const std::string& law, const std::string& condition,
                   const DeltaOptions& options);

}  // namespace motion::sim
