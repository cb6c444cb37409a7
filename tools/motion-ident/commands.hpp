#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/motion-ident/cycle_run.hpp"
#include "tools/motion-ident/tracking_gains.hpp"

namespace motion::ident_tool {

/// What both commands share: the model, the friction terms, the filter and the fit.
struct CommonOptions {
  std::string robot;       ///< NOMINAL.urdf: kinematics, and the prior for what data cannot tell
  std::string out;         ///< ID.urdf
  double stribeck_velocity_rad_s = 0.0;  ///< > 0: try a Stribeck term where the data excite it
  bool armature = true;
  double cutoff_hz = 0.0;  ///< 0 = ident::cutoff_for()
  int decimation = 10;
  double max_condition = 1e3;
};

struct SimulateOptions {
  CommonOptions common;
  std::string plant;        ///< TRUE.urdf
  Noise noise = Noise::kNone;
  std::string record_out;   ///< keep the excitation's recording here (else a file beside `out`)
  std::vector<double> bounds_rad;  ///< lo,hi per joint: self-collision-free range; empty: the joint limits
  double acceleration_limit_rad_s2 = 8.0;
  double period_s = 10.0;
  int harmonics = 5;  ///< at most control::kMaxHarmonics: the cycle plays the series itself
  int periods = 3;
  /// After the first run, run again as long as its covariance says two σ of every joint's
  /// rigid-body torque need to lie within the study's bound (at most 300 periods).
  bool periods_auto = false;
  double margin = 0.8;
  int iterations = 1500;
  std::uint64_t seed = 1;
  /// The excitation runs' law: computed torque with an integral on the nominal model carrying the
  /// payload bound, a triple pole at −ωn, ωn this or what the feedback's delay allows
  /// (tracking_gains.hpp). The computed-torque comparison keeps its own gains.
  double tracking_natural_frequency_rad_s = 30.0;
  PayloadBound payload;
  bool check = false;       ///< exit non-zero unless the figures meet the study's bounds
};

struct FitCommandOptions {
  CommonOptions common;
  std::string record;
  std::vector<std::string> axes;  ///< the recording's axis names in joint order; empty: the robot's joint names
  std::string validate;           ///< a second recording to validate on
};

/// `motion-ident simulate`: excitation, run, fit, URDF, validation and the study's figures.
/// Returns the exit code (non-zero when --check finds a figure out of bounds).
int run_simulate(const SimulateOptions& options);

/// `motion-ident fit`: the fit of a recording, the URDF, and a validation if asked.
int run_fit(const FitCommandOptions& options);

}  // namespace motion::ident_tool
