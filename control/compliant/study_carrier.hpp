#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/compliant/compliant_study.hpp"

namespace motion::control {

/// What the compliant-sensor study needs of the machine carrying the sensor (the gantry, the
/// 6-axis chain): the cell, where it starts, how a path of the virtual TCP becomes axis
/// commands (no feedforward), what its robot level regulates, and its contact experiment. The
/// study itself (identification, the learning levels, the checks) is the same for every
/// carrier. Offline set-up code.
struct StudyCarrier {
  CompliantCell* robot = nullptr;
  JointVector q0;  ///< the axes at rest at the start of every run
  Vec3 tcp0 = Vec3::Zero();  ///< the virtual TCP there, where every path starts
  std::string description;   ///< the cell, for the notes
  std::string robot_name;    ///< what the learned feedforward is for
  std::vector<std::string> axis_names;
  CompliantMountParams mount;
  CompliantSensorParams sensor;
  double encoder_resolution = 0.0;  ///< the servo's quantum in the axes' units
  double table_stiffness_n_m = 0.0;
  /// The robot level per axis: its FIR candidate fitted axis by axis and its preview filter
  /// diagonal (each joint's servo on its own), rather than coupled. The ARX candidates of the
  /// model choice (robot_model_choice.hpp) have matrix coefficients on every carrier.
  bool robot_level_per_axis = false;
  /// The validation multisines' amplitude and acceleration bounds relative to the study's
  /// default: a frequency response is only measured where the drives stay within their limits
  /// (a saturating drive distorts it, the same at every run, and the learning band with it).
  double multisine_scale = 1.0;
  /// A path of the virtual TCP (3×N) as axis commands (axes×N).
  std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)> axes_for;
  /// What the robot level regulates, from a run (axes×N, the commands' units).
  std::function<Eigen::MatrixXd(const CellRun&)> axis_response;
  /// The same cell with a sensor that only quantises, tared as `robot` is.
  std::function<std::unique_ptr<CompliantCell>()> quiet_cell;
  /// The contact experiment on this carrier.
  std::function<ForceExperimentResult(const ForceExperimentConfig&)> press;
};

/// The study on any carrier (run_compliant_study is it on the gantry).
StudyResult run_study(const StudyCarrier& carrier, const StudyOptions& options);

}  // namespace motion::control
