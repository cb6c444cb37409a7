#pragma once

#include <cstdint>

#include "drivers/cia402/device_state_machine.hpp"
#include "rt/time.hpp"

namespace motion::drivers::cia402 {

/// The simulated motor + load, and the drive's own control loops.
struct DrivePlantParams {
  double inertia_kgm2 = 0.01;        ///< motor + load, at the shaft
  double viscous_nms = 0.002;        ///< N m s / rad
  double coulomb_nm = 0.05;          ///< N m, smoothed by tanh(v / 0.01)
  double position_kp = 360.0;        ///< CSP: N m / rad (ωn ≈ 190 rad/s with 0.01 kg m²)
  double position_kd = 3.8;          ///< CSP: N m s / rad
  double velocity_kp = 3.1;          ///< CSV: N m s / rad
  double velocity_ki = 60.0;         ///< CSV: N m / rad
  double torque_limit_permille = 3000.0;
  double counts_per_rev = 131072.0;
};

/// The drive's objects the model reads (owned by whichever object dictionary holds them).
struct DriveObjects {
  std::uint32_t rated_torque_mnm = 1000;          ///< 6076h
  std::int64_t quick_stop_decel_counts_s2 = 0;    ///< 6085h
  std::int64_t following_window_counts = 5000;    ///< 6065h
  bool late_target_reached = false;               ///< quirk: target reached 50 SYNCs late
};

/// Targets of one SYNC, in drive units, each present only if the PDO mapping carries it.
struct DriveTargets {
  std::uint16_t controlword = 0;
  bool has_position = false, has_velocity = false, has_torque = false;
  std::int32_t position_counts = 0;
  std::int32_t velocity_counts_s = 0;
  std::int16_t torque_permille = 0;
};

/// What the drive reports at a SYNC, in drive units.
struct DriveSample {
  std::uint16_t statusword = 0;
  std::int8_t mode_display = 0;
  std::int32_t position_counts = 0;
  std::int32_t velocity_counts_s = 0;
  std::int16_t torque_permille = 0;
  std::uint16_t error_code = 0;
};

/// A CiA 402 servo drive as the drive simulators run it, whatever the fieldbus: the device
/// state machine, the drive's CSP/CSV/CST loops, the quick-stop and fault-reaction ramps, and a
/// rigid plant with viscous and Coulomb friction integrated in 100 µs steps. Targets apply at a
/// SYNC (CANopen SYNC or EtherCAT SYNC0). Allocation-free; not tied to a thread.
class DriveModel {
 public:
  explicit DriveModel(const DrivePlantParams& plant = {}) noexcept : plant_(plant) {}

  /// Power-up done at `now` (transition 1), in `mode` (6060h).
  void power_up(rt::Nanos now, std::int8_t mode) noexcept;
  /// Integrates the plant up to `now`.
  void advance_to(rt::Nanos now, const DriveObjects& objects) noexcept;
  /// A SYNC at `now`: integrates to it, applies `targets` (if any) and the requested mode
  /// (6060h), and returns what the drive samples at that SYNC.
  DriveSample on_sync(rt::Nanos now, const DriveTargets* targets, std::int8_t requested_mode,
                      const DriveObjects& objects) noexcept;
  /// A controlword outside a SYNC (an SDO write of 6040h, a connection loss).
  void controlword(std::uint16_t cw) noexcept { dsm_.on_controlword(cw); }
  /// Quick stop from Operation Enabled, else disable voltage (6007h option 3).
  void quick_stop_or_disable() noexcept;
  /// A drive fault (603Fh = code): Fault Reaction Active, then Fault.
  void raise_fault(std::uint16_t code) noexcept;
  void clear_error() noexcept { error_code_ = 0; }

  DriveState state() const noexcept { return dsm_.state(); }
  std::uint16_t statusword() const noexcept { return dsm_.statusword(); }
  std::int8_t mode_display() const noexcept { return mode_display_; }
  std::uint16_t error_code() const noexcept { return error_code_; }
  double position_rad() const noexcept { return q_; }
  double velocity_rad_s() const noexcept { return v_; }
  double torque_nm() const noexcept { return tau_; }
  double rad_per_count() const noexcept;
  const DrivePlantParams& plant() const noexcept { return plant_; }

 private:
  DrivePlantParams plant_;
  DeviceStateMachine dsm_;
  std::int8_t mode_display_ = 0;
  double q_ = 0.0, v_ = 0.0, tau_ = 0.0, integ_ = 0.0;
  double target_q_ = 0.0, prev_target_q_ = 0.0, target_v_ = 0.0, target_tau_ = 0.0;
  double qs_v_ref_ = 0.0;
  rt::Nanos plant_t_ = 0;
  rt::Nanos last_sync_ns_ = 0;
  double sync_interval_s_ = 1e-3;
  std::uint32_t target_reached_delay_ = 0;
  std::uint8_t prev_state_ = 0;
  std::uint16_t error_code_ = 0;
};

}  // namespace motion::drivers::cia402
