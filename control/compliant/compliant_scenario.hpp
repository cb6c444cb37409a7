#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "control/compliant/compliant_robot.hpp"

namespace motion::control {

/// The compliant-sensor study's cell, stated once: a gantry at a 250 Hz command interface, a
/// tool of 4 kg on a 6-D compliant mount whose centre of mass sits beside and below the
/// compliance centre (so a vertical acceleration tilts it), a stiff table for the contact
/// experiments, and the paths and test signals. Offline set-up and simulation code.
struct CompliantScenario {
  CompliantRobotParams robot;
  Vec3 start_flange_m{0.4, 0.3, 0.5};   ///< every run starts at rest here
  // The table under the tool (contact experiments).
  double table_stiffness_n_m = 2.0e6;
  double table_damping_ratio = 0.2;     ///< of the tool's mass on the table's spring
  double table_friction = 0.2;
  double table_gap_m = 1.0e-3;          ///< TCP above the table at the start
};

/// The scenario's stated parameters.
CompliantScenario default_scenario();

/// A rest-to-rest path of the TCP: `rest_before_s` at `start`, then for each leg a quintic to
/// its goal in its duration followed by its dwell, then `rest_after_s`. 3×N at `period_s`.
struct PathLeg {
  Vec3 goal_m;
  double duration_s;
  double dwell_s;
};
Eigen::MatrixXd sample_path(const Vec3& start_m, const std::vector<PathLeg>& legs, double rest_before_s,
                            double rest_after_s, double period_s);

/// A logarithmic sine sweep from f0 to f1 on one axis after the other (each `duration_s` long,
/// faded in and out over 10 % so each starts and ends at rest), amplitude min(amplitude_m,
/// acceleration / (2πf)²): a chirp as the reference scheme identifies with, limited in acceleration so the
/// high frequencies stay within the drives. One row per entry of `centre_m`, offsets from it.
Eigen::MatrixXd sample_chirp(const Eigen::VectorXd& centre_m, double f0_hz, double f1_hz, double duration_s, double amplitude_m,
                             double acceleration_m_s2, double period_s, double rest_s);

/// The study's paths (TCP coordinates, base frame), all from the TCP `p0` at rest, sampled at
/// `period_s` (the scenario's forms: from its start pose's TCP at its interface period):
/// the reference experiment's back-and-forth along z;
Eigen::MatrixXd back_and_forth_z(const Vec3& p0, double period_s);
Eigen::MatrixXd back_and_forth_z(const CompliantScenario& s);
/// each axis in turn, back and forth (the reference experiment's test trajectory);
Eigen::MatrixXd axis_by_axis(const Vec3& p0, double period_s);
Eigen::MatrixXd axis_by_axis(const CompliantScenario& s);
/// the back-and-forth along z, slower and shorter (a second speed for training);
Eigen::MatrixXd back_and_forth_z_slow(const Vec3& p0, double period_s);
Eigen::MatrixXd back_and_forth_z_slow(const CompliantScenario& s);
/// and a path never trained on: a diagonal climb in x–z, a move in y and down, back home.
Eigen::MatrixXd unseen_path(const Vec3& p0, double period_s);
Eigen::MatrixXd unseen_path(const CompliantScenario& s);

/// The start pose's TCP.
Vec3 start_tcp(const CompliantScenario& s);

/// One run of the cell: from rest with the axes at `start`, the command sequence (axis
/// positions, one row per axis), every reading kept. The start is the cell's, not the command's: a
/// learned command that moves its first sample asks for a step, as it would on the robot.
struct CellRun {
  std::vector<RobotReading> readings;  ///< readings[k] before command k
  /// x_a + s_a as measured (3×N), what the end-effector level regulates.
  Eigen::MatrixXd measured_tcp() const;
  /// x_a (3×N) as the encoders report it.
  Eigen::MatrixXd arm() const;
  /// The true TCP (3×N), for judging.
  Eigen::MatrixXd true_tcp() const;
  /// s_a as measured (6×N).
  Eigen::MatrixXd displacement() const;
  /// The true displacement (6×N), for judging.
  Eigen::MatrixXd true_displacement() const;
  /// The quantised encoders (axes×N), what the robot level regulates.
  Eigen::MatrixXd joints() const;
};

CellRun run_commands(CompliantCell& robot, const JointVector& start, const Eigen::MatrixXd& axis_commands,
                     std::uint64_t seed);

}  // namespace motion::control
