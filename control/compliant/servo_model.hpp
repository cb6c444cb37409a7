#pragma once

#include <array>

#include "control/types.hpp"

namespace motion::control {

/// The "standard robot controller" a manufacturer ships: per axis a position loop (gain K_v)
/// around a PI velocity loop on the drive's inertia estimate, running at the servo rate, fed
/// through a command interface that runs slower, delays every command by a few interface
/// cycles and interpolates linearly between consecutive commands (optionally low-passing the
/// result, as some interfaces do). The position loop has no velocity feedforward, so the
/// closed loop lags like a first-order system of bandwidth K_v plus the delay: what the robot
/// level's learned feedforward has to undo.
struct ServoParams {
  double interface_period_s = 0.004;     ///< T of the command interface
  int ticks_per_interface = 4;           ///< servo ticks per interface cycle (1 kHz here)
  int delay_cycles = 3;                  ///< interface cycles from a command to its first use
  double position_gain_1_s = 50.0;       ///< K_v
  double velocity_bandwidth_rad_s = 400.0;  ///< ω_v: proportional gain M̂ ω_v
  double velocity_integral_rad_s = 100.0;   ///< ω_i: the PI corner
  double command_filter_s = 0.0;         ///< first-order filter on the interpolated command, 0 = none
  double encoder_resolution_m = 1e-7;    ///< position quantum the servo (and the interface) reads
  double velocity_filter_s = 5e-4;       ///< first-order filter on the differenced encoder
  JointVector axis_mass_kg;              ///< M̂ per axis, > 0
  JointVector force_limit_n;             ///< |u| ≤ limit per axis, > 0
};

/// Longest delay the fixed command ring holds.
inline constexpr int kMaxServoDelayCycles = 14;

class StandardServo {
 public:
  /// Throws std::invalid_argument naming the first invalid parameter (sizes must equal `axes`).
  StandardServo(Eigen::Index axes, const ServoParams& params);

  const ServoParams& params() const noexcept { return params_; }
  double servo_period_s() const noexcept { return params_.interface_period_s / params_.ticks_per_interface; }

  /// At rest at `q` with every pending command equal to it, the integrators holding `hold_n`
  /// (e.g. the weight on a vertical axis). RT-safe.
  void reset(const JointVector& q, const JointVector& hold_n) noexcept;
  /// The command of this interface cycle (enters the delay line). RT-safe.
  void command(const JointVector& q_c) noexcept;
  /// Motor force for servo tick `tick` (0 … ticks_per_interface − 1) of the current interface
  /// cycle, from the axis positions (quantised here, as an encoder would). RT-safe.
  const JointVector& update(int tick, const JointVector& position_m) noexcept;
  /// The quantised position the servo last read (what the interface reports). RT-safe.
  const JointVector& measured() const noexcept { return measured_; }

 private:
  ServoParams params_;
  Eigen::Index n_;
  std::array<JointVector, kMaxServoDelayCycles + 2> ring_;
  int head_ = 0;  // ring_[head_] is the newest command
  JointVector reference_, measured_, previous_, velocity_, integral_, force_;
};

}  // namespace motion::control
