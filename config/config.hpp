#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "config/kinds.hpp"
#include "rt/capacities.hpp"

namespace motion::config {

/// At most this many axes in one config, and waypoints in its program (rt/capacities.hpp).
inline constexpr std::size_t kMaxAxes = rt::kMaxAxes;
inline constexpr std::size_t kMaxProgramWaypoints = rt::kMaxProgramWaypoints;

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

/// An axis's CiA 402 drive on a CANopen bus. The PDO mappings default to the mode's standard
/// set: RPDO1 = controlword + the mode's target; TPDO1 = statusword + position actual,
/// TPDO2 = velocity actual + torque actual. Objects are [index, sub-index] pairs.
struct CanDriveConfig {
  int node_id = 0;                    ///< 1..127; 0 = not on a CANopen bus
  DriveMode mode = DriveMode::kCst;   ///< csp, csv, cst
  double gear_ratio = 1.0;            ///< motor turns per joint turn
  int rated_torque_mnm = 1000;        ///< 6076h: the drive's rated torque (mN m)
  double heartbeat_producer_ms = 20;  ///< the drive's 1017h
  double heartbeat_consumer_ms = 60;  ///< the master declares the drive lost after this
  int abort_connection_option = 3;    ///< 6007h: 1 fault, 2 disable voltage, 3 quick stop
  std::vector<std::vector<std::vector<int>>> rpdos;  ///< explicit mapping ([index, sub] in decimal), else the default
  std::vector<std::vector<std::vector<int>>> tpdos;
};

/// The drive, when the axis is on an EtherCAT bus: one CiA 402 slave over CoE, found by its
/// position on the segment and checked against its SII identity at bring-up.
struct EthercatDriveConfig {
  int position = -1;                ///< auto-increment position, 0 = next to the master; -1 = not on EtherCAT
  std::int64_t vendor_id = 0;       ///< expected SII vendor id; 0 accepts any
  std::int64_t product_code = 0;    ///< expected SII product code; 0 accepts any
  DriveMode mode = DriveMode::kCsp; ///< csp, csv, cst
  double gear_ratio = 1.0;          ///< motor turns per joint turn
  int rated_torque_mnm = 1000;      ///< 6076h: the drive's rated torque (mN m)
  std::vector<std::vector<int>> rx_objects;  ///< RxPDO 1600h entries [index, sub]; empty: the mode's default
  std::vector<std::vector<int>> tx_objects;  ///< TxPDO 1A00h entries [index, sub]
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
  double inertia_kgm2 = 0.0;                ///< motor + load at the shaft; 0 = not given (CAN groups' model)
  double initial_position_rad = 0.0;        ///< simulated plant's start
  FrictionConfig friction;                  ///< simulated plant's true friction
  CanDriveConfig can;                       ///< the drive, when the axis is on a CANopen bus
  EthercatDriveConfig ethercat;             ///< the drive, when the axis is on an EtherCAT bus
};

/// A flat surface of a simulated bus's environment (a table, a wall) that the tool point
/// touches: spring and damper along the normal, Coulomb friction across it.
struct ContactPlaneConfig {
  std::vector<double> point_m;                ///< [x, y, z], a point on the surface (base frame)
  std::vector<double> normal{0.0, 0.0, 1.0};  ///< out of the material, towards free space
  double stiffness_n_m = 0.0;                 ///< k_env > 0
  double damping_n_s_m = 0.0;                 ///< ≥ 0
  double friction_coefficient = 0.0;          ///< Coulomb μ ≥ 0
  double friction_velocity_m_s = 1e-3;        ///< below this sliding speed friction grows linearly
};

/// A simulated 6-axis force/torque sensor at the flange (the chain's last link frame, the
/// delta's platform): σ of white noise per component, bias, range, low-pass; seeded.
struct ForceSensorConfig {
  bool enabled = false;                               ///< environment.sensor given
  std::vector<double> force_noise_n{0.0, 0.0, 0.0};   ///< σ per component, ≥ 0
  std::vector<double> torque_noise_nm{0.0, 0.0, 0.0};
  std::vector<double> force_bias_n{0.0, 0.0, 0.0};
  std::vector<double> torque_bias_nm{0.0, 0.0, 0.0};
  double force_range_n = 500.0;
  double torque_range_nm = 50.0;
  double cutoff_hz = 200.0;        ///< first-order low-pass, below the Nyquist frequency
  std::int64_t seed = 1;
  int tare_samples = 0;            ///< at start, the mean of this many readings becomes the zero; 0 = none
};

/// What a simulated bus's tool touches, and the sensor that feels it (plant chain or delta3).
struct EnvironmentConfig {
  bool enabled = false;  ///< environment given
  std::vector<ContactPlaneConfig> planes;
  ForceSensorConfig sensor;
};

struct BusConfig {
  std::string name;
  BackendKind backend = BackendKind::kSim;  ///< sim, canopen, ethercat
  PlantKind plant = PlantKind::kRigid2Link;  ///< sim plant: rigid_2link, flexible_2link, chain, delta3
  std::string robot;                  ///< plant chain: URDF or YAML robot file; delta3: a `kind: delta3` file (relative to the config)
  double joint_stiffness_nm_rad = 10000.0;  ///< plant flexible_2link: K1 = K2
  std::string interface = "can0";     ///< backend canopen: the SocketCAN interface; ethercat: the Ethernet one (required)
  int bitrate_bps = 1000000;          ///< backend canopen: for the bus-load check
  double master_heartbeat_ms = 10;    ///< backend canopen: the master's heartbeat period
  double drive_consumer_time_ms = 100;  ///< backend canopen: each drive's 1016h for the master
  double boot_timeout_ms = 3000;      ///< backend canopen: boot-up deadline
  int stale_after_cycles = 3;         ///< backend canopen: cycles without all TPDOs → feedback stale
  int frame_error_limit = 3;          ///< backend canopen: malformed frames in a row per node → fault
  double sync0_shift_us = 0.0;        ///< backend ethercat: SYNC0 fires this long after t_k
  int lost_frame_limit = 3;           ///< backend ethercat: cycle frames lost in a row → fault
  int wkc_error_limit = 3;            ///< backend ethercat: wrong working counters in a row → fault
  double watchdog_ms = 100;           ///< backend ethercat: the slaves' process-data watchdog
  int substeps = 10;                  ///< RK4 steps per cycle
  std::int64_t sync_period_us = 0;    ///< SYNC period; default rt.period_us (one SYNC per cycle)
  std::vector<std::string> axes;      ///< axis names in process-image order
  EnvironmentConfig environment;      ///< backend sim: surfaces and a force/torque sensor
};

struct PidGainsConfig {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double kaw = 0.0;  ///< back-calculation gain (1/s); 0 = default from Ti, Td
};

struct PidConfig {
  AntiWindupKind anti_windup = AntiWindupKind::kBackCalculation;  ///< none, conditional, back_calculation
  bool gravity_feedforward = true;
  std::vector<PidGainsConfig> gains;  ///< one per axis of the group, in group order
};

/// Computed torque: the outer loop's poles per axis, Kp = ωn², Kd = 2ζωn.
struct CtcGainsConfig {
  double natural_frequency_rad_s = 20.0;
  double damping_ratio = 1.0;
};

/// Slotine–Li sliding variable r = ė + Λe and its damping K, per axis (robust and adaptive CTC).
struct PassivityGainsConfig {
  double lambda_rad_s = 10.0;
  double k_nm_s = 50.0;
};

struct CtcConfig {
  std::vector<CtcGainsConfig> gains;  ///< one per axis, in group order
};

struct RobustCtcConfig {
  std::vector<PassivityGainsConfig> gains;
  double rho = 1.0;       ///< bound on the parameter error the law is robust to
  double epsilon = 0.01;  ///< boundary layer against chattering
};

struct AdaptiveCtcConfig {
  std::vector<PassivityGainsConfig> gains;
  double adaptation_gain = 1.0;  ///< Γ, the same for every parameter
  bool torque_scale = true;      ///< regressor: one torque-scale factor per joint
  bool constant_bias = true;     ///< regressor: one constant torque bias per joint
};

/// The target impedance of one task axis, M_d x̃̈ + B_d x̃̇ + K_d x̃ = F_ext (translation axes in
/// kg, N s/m, N/m; rotation axes in kg m², N m s/rad, N m/rad).
struct ImpedanceAxisConfig {
  bool given = false;
  double inertia = 0.0;
  double damping = 0.0;
  double stiffness = 0.0;
};

/// Task axes of the impedance section, in the law's order.
inline constexpr std::array<std::string_view, 6> kTaskAxisNames{"x", "y", "z", "rx", "ry", "rz"};

/// Cartesian impedance of the group's tool (control/laws/impedance_params.hpp has the rules).
struct ImpedanceConfig {
  bool enabled = false;  ///< impedance given
  std::array<ImpedanceAxisConfig, 6> axes{};  ///< x, y, z, rx, ry, rz: the robot's task axes each
  WrenchSourceKind wrench = WrenchSourceKind::kSensor;  ///< sensor, none
  double posture_frequency_rad_s = 5.0;
  double posture_damping_ratio = 1.0;
  double max_apparent_mass_kg = 100.0;
  double characteristic_length_m = 0.5;
  double force_bandwidth_rad_s = 2.0;
  double force_offset_limit_m = 0.05;
  double force_offset_rate_m_s = 0.01;
  double gain_ramp_s = 0.2;
};

/// The compliant-sensor cell's force law (control/compliant/compliant_force_law.hpp). Its tool
/// inertia, sensor compliance and filters come from the group's `feedforward` file.
struct CompliantForceConfig {
  bool enabled = false;                 ///< compliant_force given
  double object_stiffness_n_m = 0.0;    ///< what the controller believes of the object it presses on, > 0
  double impact_fraction = 0.2;         ///< the approach speed lets the impact peak at this × f_d
  bool end_effector_feedforward = true; ///< false: the robot level only (the study's iteration 0)
};

struct GroupConfig {
  std::string name;
  std::vector<std::string> axes;
  LawKind law = LawKind::kPid;        ///< pid, ctc, robust_ctc, adaptive_ctc, impedance
  double velocity_filter_hz = 150.0;  ///< cut-off of the filtered-difference velocity estimate
  bool friction_feedforward = false;  ///< add the friction model at the reference velocity (the model file's, else the axes')
  /// The robot file the group's model-based laws and kinematics read (relative to the config),
  /// apart from the plant's: empty = the bus's robot. Of the bus plant's kind; its joints must
  /// match the plant's (motiond's check).
  std::string model;
  PidConfig pid;
  CtcConfig ctc;
  RobustCtcConfig robust_ctc;
  AdaptiveCtcConfig adaptive_ctc;
  ImpedanceConfig impedance;
  /// A learned feedforward file (`motion-sim compliant --save`), relative to the config; law
  /// compliant_force needs it. Refused when learned for other axes or another period.
  std::string feedforward;
  CompliantForceConfig compliant_force;
};

/// How many gain sets (one per axis when complete) the group's config gives for `law`.
inline std::size_t gain_sets(const GroupConfig& group, LawKind law) {
  switch (law) {
    case LawKind::kPid: return group.pid.gains.size();
    case LawKind::kCtc: return group.ctc.gains.size();
    case LawKind::kRobustCtc: return group.robust_ctc.gains.size();
    case LawKind::kAdaptiveCtc: return group.adaptive_ctc.gains.size();
    case LawKind::kImpedance: return group.impedance.enabled ? group.axes.size() : 0;  // one section for all
    case LawKind::kCompliantForce: return group.compliant_force.enabled ? group.axes.size() : 0;
  }
  return 0;
}

/// A circle in the workspace for the program's group to trace through its robot's inverse
/// kinematics every cycle, one revolution rest to rest under the time law, from centre + r·e₁,
/// e₁ = start_direction projected into the plane, turning right-handed about `normal`.
struct CircleConfig {
  bool enabled = false;               ///< program.circle given
  std::vector<double> centre_m;       ///< [x, y, z] in the robot's base frame
  double radius_m = 0.0;
  std::vector<double> normal{0.0, 0.0, 1.0};
  std::vector<double> start_direction{1.0, 0.0, 0.0};
  CircleTimeLaw time_law = CircleTimeLaw::kQuintic;
  double duration_s = 0.0;            ///< quintic: one revolution
  double speed_m_s = 0.0;             ///< trapezoid: cruise speed on the arc
  double acceleration_m_s2 = 0.0;     ///< trapezoid: on the arc
};

/// A demonstration program the daemon runs on its own: move through waypoints and repeat, or
/// move to a circle's start and trace the circle (then dwell and trace it again).
struct ProgramConfig {
  bool enabled = true;
  std::string group;                          ///< which group moves
  bool auto_enable = true;                    ///< enable the group at start
  std::vector<std::vector<double>> waypoints; ///< joint positions (rad), one list per point
  CircleConfig circle;                        ///< instead of waypoints
  double move_time_s = 2.0;                   ///< at least; stretched to respect v/a/j limits
  double dwell_s = 0.5;
  bool repeat = true;
};

/// The flight recorder: the last `cycles` cycles of every axis, dumped as CSV on a fault.
struct RecorderConfig {
  int cycles = 1000;
  std::string directory;  ///< empty: $STATE_DIRECTORY (systemd), else /var/lib/motiond
};

/// DDS-Security: PKI-DH authentication, signed governance and permissions, AES-GCM. The files
/// are those tools/make-test-pki.sh writes into `pki_dir` for `identity`.
struct DdsSecurityConfig {
  bool enabled = false;
  std::string pki_dir;
  std::string identity = "motiond";
};

/// The non-RT DDS side: telemetry and commands. Traffic stays on shared memory and UDP on the
/// listed interfaces (default: loopback only, no multicast).
struct DdsConfig {
  bool enabled = true;
  int domain_id = 0;
  std::string participant_name = "motiond";
  bool shared_memory = true;
  std::vector<std::string> udp_interfaces{"127.0.0.1"};
  std::vector<std::string> initial_peers{"127.0.0.1"};
  int state_decimation = 1;           ///< every Nth cycle into motiond/state
  int state_batch = 10;               ///< cycles per motiond/state message
  double joint_states_rate_hz = 100;  ///< rt/joint_states; 0 = off
  double stats_rate_hz = 1.0;
  std::string frame_id;
  DdsSecurityConfig security;
};

/// E-stop inputs besides SIGUSR1 and the command: a file whose presence means "stop".
struct EStopConfig {
  std::string input_file;  ///< empty: no file input
};

struct Config {
  std::string source;  ///< file name, or "<embedded default>"
  ClockKind clock = ClockKind::kReal;  ///< real, sim
  RtConfig rt;
  LogConfig log;
  std::vector<AxisConfig> axes;
  std::vector<BusConfig> buses;
  std::vector<GroupConfig> groups;
  ProgramConfig program;
  DdsConfig dds;
  RecorderConfig recorder;
  EStopConfig estop;
};

}  // namespace motion::config
