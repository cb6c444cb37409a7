#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "rt/capacities.hpp"
#include "rt/time.hpp"

namespace motion::drivers {

/// Compile-time maximum axes per bus: process images are fixed arrays, never resized.
inline constexpr std::size_t kMaxAxes = rt::kMaxAxes;

/// CiA 402 modes of operation (6060h / 6061h).
enum class OperatingMode : std::int8_t {
  kNone = 0,
  kCyclicSyncPosition = 8,   ///< CSP
  kCyclicSyncVelocity = 9,   ///< CSV
  kCyclicSyncTorque = 10,    ///< CST
};

/// One axis's inputs from the drive, in SI units at the joint, stamped DC-style.
struct AxisFeedback {
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;  ///< as the drive reports it (may be a raw difference)
  double torque_nm = 0.0;       ///< actual torque the drive reports
  std::uint16_t statusword = 0; ///< 6041h
  OperatingMode mode_display = OperatingMode::kNone;  ///< 6061h
  std::uint16_t error_code = 0; ///< 603Fh / last EMCY error code, 0 if none
  rt::Nanos sample_time_ns = 0; ///< when the drive sampled it, on the master's time base
  rt::Nanos received_ns = 0;    ///< when the master received it
  bool fresh = false;           ///< true only when new data arrived in this cycle
  /// The drive's inputs carry its torque (6077h): false when its PDOs do not, and torque_nm is
  /// then no reading (left 0 so that the safety monitor's finiteness check holds).
  bool torque_reported = true;
};

/// One axis's outputs to the drive.
struct AxisCommand {
  std::uint16_t controlword = 0;  ///< 6040h
  OperatingMode mode = OperatingMode::kCyclicSyncTorque;  ///< 6060h
  double target_position_rad = 0.0;  ///< 607Ah (CSP)
  double target_velocity_rad_s = 0.0;  ///< 60FFh (CSV)
  double target_torque_nm = 0.0;   ///< 6071h (CST), or torque offset in CSP/CSV
};

/// A 6-axis force/torque sensor's sample (an F/T slave's inputs), sensor axes, torque about
/// the sensor's origin.
struct WrenchFeedback {
  std::array<double, 3> force_n{};
  std::array<double, 3> torque_nm{};
  rt::Nanos sample_time_ns = 0;
  bool saturated = false;  ///< a gauge hit its range in this sample
  bool fresh = false;      ///< true only when the bus has a sensor and sampled it this cycle
};

/// A compliant sensor's sample: the tool centre point's displacement from the virtual TCP
/// (translation m, then the rotation vector rad; base axes), in the distance convention, tared.
struct DisplacementFeedback {
  std::array<double, 6> s{};
  rt::Nanos sample_time_ns = 0;
  bool fresh = false;  ///< true only when the bus has a compliant sensor and sampled it this cycle
};

/// The fixed image a bus exchanges with the cycle each period, as an EtherCAT master does.
struct ProcessImage {
  std::size_t axis_count = 0;
  std::array<AxisFeedback, kMaxAxes> feedback{};
  std::array<AxisCommand, kMaxAxes> command{};
  WrenchFeedback wrench{};  ///< the bus's force/torque sensor, if it has one
  DisplacementFeedback displacement{};  ///< the bus's compliant sensor, if it has one
};

}  // namespace motion::drivers
