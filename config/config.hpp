#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace motion::config {

/// At most this many axes in one config; equals drivers::kMaxAxes (the process image size),
/// which the daemon static_asserts, since config/ depends on nothing else in the tree.
inline constexpr std::size_t kMaxAxes = 8;

/// The validated configuration: plain immutable values, built once before the loop starts.
/// Units are in the names. The RT side never sees this struct, only what the daemon derives.

struct RtConfig {
  std::int64_t period_us = 1000;  ///< cycle period T (µs); 125 µs = 8 kHz
  std::int64_t shift_us = 200;    ///< wake this long before the SYNC instant t_k
  int priority = 80;              ///< SCHED_FIFO priority 1..99, 0 = SCHED_OTHER
  int cpu = -1;                   ///< pin the RT thread; -1 = not pinned
  bool lock_memory = true;
  bool enforce = false;           ///< refuse to start if any RT set-up step is refused
  int overrun_limit = 10;         ///< K overruns in a row → group stop
  int stack_prefault_kib = 512;
  int ready_after_cycles = 100;   ///< clean cycles (no overrun, every bus ok) before READY=1
  /// TEST HOOK, never for production: the RT loop blocks after this many cycles (0 = off), so
  /// tests can check that a stalled loop stops feeding the systemd watchdog.
  std::int64_t test_stall_after_cycles = 0;
};

struct LogConfig {
  std::string level = "info";       ///< trace, debug, info, warn, error, critical, off
  double status_interval_s = 2.0;   ///< one-line status every so often; 0 = never
};

struct FrictionConfig {
  double coulomb_nm = 0.0;
  double static_nm = 0.0;
  double stribeck_velocity_rad_s = 0.1;
  double viscous_nm_s = 0.0;
};

struct AxisConfig {
  std::string name;
  double torque_limit_nm = 100.0;           ///< also the simulated drive's rating
  double velocity_limit_rad_s = 3.0;
  double acceleration_limit_rad_s2 = 10.0;
  double jerk_limit_rad_s3 = 100.0;
  double position_min_rad = -6.3;
  double position_max_rad = 6.3;
  double following_error_limit_rad = 0.2;   ///< |q_ref − q| above base + k·|v_ref| → axis fault
  double following_error_velocity_gain_s = 0.0;  ///< k of that limit (s): allowance grows with speed
  double velocity_fault_rad_s = 0.0;        ///< |v| above this → axis fault; default 1.5 × velocity limit
  double drive_rated_torque_nm = 0.0;       ///< the drive's rating; default torque_limit_nm
  double encoder_counts_per_rev = 131072.0;
  double initial_position_rad = 0.0;        ///< simulated plant's start
  FrictionConfig friction;                  ///< simulated plant's true friction
};

struct BusConfig {
  std::string name;
  std::string backend = "sim";        ///< sim
  std::string plant = "rigid_2link";  ///< sim plant: rigid_2link
  int substeps = 10;                  ///< RK4 steps per cycle
  std::int64_t sync_period_us = 0;    ///< SYNC period; default rt.period_us (one SYNC per cycle)
  std::vector<std::string> axes;      ///< axis names in process-image order
};

struct PidGainsConfig {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double kaw = 0.0;  ///< back-calculation gain (1/s); 0 = default from Ti, Td
};

struct PidConfig {
  std::string anti_windup = "back_calculation";  ///< none, conditional, back_calculation
  bool gravity_feedforward = true;
  std::vector<PidGainsConfig> gains;  ///< one per axis of the group, in group order
};

struct GroupConfig {
  std::string name;
  std::vector<std::string> axes;
  std::string law = "pid";            ///< pid
  double velocity_filter_hz = 150.0;  ///< cut-off of the filtered-difference velocity estimate
  PidConfig pid;
};

/// A demonstration program the daemon runs on its own: move through waypoints and repeat.
struct ProgramConfig {
  bool enabled = true;
  std::string group;                          ///< which group moves
  bool auto_enable = true;                    ///< enable the group at start
  std::vector<std::vector<double>> waypoints; ///< joint positions (rad), one list per point
  double move_time_s = 2.0;                   ///< at least; stretched to respect v/a/j limits
  double dwell_s = 0.5;
  bool repeat = true;
};

/// The flight recorder: the last `cycles` cycles of every axis, dumped as CSV on a fault.
struct RecorderConfig {
  int cycles = 1000;
  std::string directory;  ///< empty: $STATE_DIRECTORY (systemd), else /var/lib/motiond
};

/// E-stop inputs besides SIGUSR1 and the command: a file whose presence means "stop".
struct EStopConfig {
  std::string input_file;  ///< empty: no file input
};

struct Config {
  std::string source;  ///< file name, or "<embedded default>"
  std::string clock = "real";  ///< real, sim
  RtConfig rt;
  LogConfig log;
  std::vector<AxisConfig> axes;
  std::vector<BusConfig> buses;
  std::vector<GroupConfig> groups;
  ProgramConfig program;
  RecorderConfig recorder;
  EStopConfig estop;
};

}  // namespace motion::config
