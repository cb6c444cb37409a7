#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/compliant/force_experiment.hpp"
#include "control/compliant/learned_feedforward.hpp"

namespace motion::control {

/// The compliant-sensor study (the reference scheme's sections 3–5, with numbers): identify, learn
/// and judge, on the scenario's gantry, every model the controller uses coming from its own
/// test runs. Offline set-up and simulation code.
struct StudyOptions {
  int robot_iterations = 6;     ///< regressions of the robot level's preview filter
  int tool_iterations = 8;      ///< end-effector corrections on the back-and-forth path
  int training_iterations = 6;  ///< end-effector corrections on each training path of step 3
  int robot_fir_order = 20;     ///< n_b of the servo's model
  int robot_max_na = 4;         ///< its output order is chosen among the FIR model and n_a = 0 … this
  int robot_filter_future = 30; ///< n of eq. 5
  int tool_order = 4;           ///< n_a = n_b of the IIR model
  int tool_filter_past = 10;    ///< n₁ of eq. 10
  int tool_filter_future = 20;  ///< n₂ of eq. 10
  double prior_sigma_m = 0.01;  ///< σ_Δ of a correction (the information filter's prior)
  double contraction = 0.5;     ///< the learning filter Q keeps |Q| ρ below this at every measured f
  double calibration_error = 0.01;  ///< the sensor compliance the controller uses is (1 + this) × true
  double environment_belief = 1.5;  ///< the object compliance the controller uses is this × true
  /// A first-order low-pass in the robot's command interface (s, 0 = none), as the reference
  /// robot interface had: the levels above must then undo it too.
  double interface_filter_s = 0.0;
  std::uint64_t seed = 1;
  bool record = false;          ///< keep the traces for plots
};

/// One line of the study's table.
struct StudyRow {
  std::string experiment;
  int iteration = 0;
  std::string metric;
  double value = 0.0;
};

/// A claim of the study, computed from the runs.
struct StudyClaim {
  std::string text;
  bool holds = false;
  std::string evidence;
};

/// Time series of one run on a path, for plots (columns are samples).
struct PathTrace {
  Eigen::VectorXd t_s;
  Eigen::MatrixXd target_m;        ///< x_t, 3×N
  Eigen::MatrixXd displacement;    ///< true s_a, 6×N
  Eigen::MatrixXd error_m;         ///< x_a + s_a − x_t (true), 3×N
};

struct StudyResult {
  std::vector<StudyRow> rows;
  std::vector<StudyClaim> claims;
  std::vector<std::string> notes;  ///< what was identified, with condition numbers
  bool complete = false;           ///< false: a fit was refused and the study stopped (see notes)
  LearnedFeedforward feedforward;
  PathTrace before, after;              ///< the back-and-forth path, iteration 0 and the kept one
  int kept_iteration = 0;               ///< the end-effector learning's kept run (least measured error)
  PathTrace unseen_before, unseen_after;
  std::vector<ForceSample> force_trace;
};

StudyResult run_compliant_study(const StudyOptions& options);

class ChainModel;
/// The same study with the 6-axis chain `arm` (config/robots/ur5.urdf) as the sensor's carrier
/// (control/compliant/compliant_chain_scenario.hpp): the robot level on the joints, the
/// end-effector level on the TCP through the chain's kinematics. Its feedforward is for
/// kCompliantChainRobot. `wrist_rotor_kgm2`: the wrist joints' reflected rotor inertia
/// (kChainArmatureWrist is the scenario's).
StudyResult run_compliant_chain_study(const StudyOptions& options, const ChainModel& arm, double wrist_rotor_kgm2);

/// RMS and maximum of the Euclidean norm of each column (the TCP's distance from its target).
double rms_norm(const Eigen::MatrixXd& error);
double max_norm(const Eigen::MatrixXd& error);

}  // namespace motion::control
