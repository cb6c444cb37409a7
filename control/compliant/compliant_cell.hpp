#pragma once

#include <cstdint>

#include "control/models/spatial.hpp"
#include "control/types.hpp"

namespace motion::control {

/// What the cell reports once per interface cycle.
struct RobotReading {
  Vec3 arm_m = Vec3::Zero();            ///< x_a: virtual TCP from the quantised encoders
  Vec6 displacement = Vec6::Zero();     ///< s_a as the sensor reports it (noisy, tared), base axes
  JointVector joints;                   ///< the quantised encoders (what the servo reads)
  // Truth, for judging a run (never for control):
  Vec6 true_displacement = Vec6::Zero();  ///< s_a minus its value at rest in free space
  Vec3 true_tcp_m = Vec3::Zero();         ///< the TCP minus its sag at rest in free space
  Vec3 contact_force_n = Vec3::Zero();    ///< on the tool, from the object
  bool in_contact = false;
};

/// A compliant-sensor cell as an outer controller sees it through the command interface,
/// whatever carries the sensor (the gantry, the 6-axis chain): once per interface cycle it
/// reports x_a and s_a, then takes one command of the axes (positions) and runs its servo and
/// plant through the cycle.
class CompliantCell {
 public:
  virtual ~CompliantCell() = default;
  virtual Eigen::Index axes() const noexcept = 0;
  virtual double period_s() const noexcept = 0;
  /// At rest with the axes at `q`, the tool hanging in equilibrium, the servo holding it, the
  /// sensor's noise sequence restarted at `seed`. Set-up code, allocation-free.
  virtual void reset(const JointVector& q, std::uint64_t seed) noexcept = 0;
  /// The reading at the start of the current interface cycle. RT-safe.
  virtual RobotReading read() noexcept = 0;
  /// Applies `q_c` and advances one interface period. RT-safe.
  virtual void cycle(const JointVector& q_c) noexcept = 0;
  /// One interface period commanding the axes where the last reset put them. RT-safe.
  virtual void hold() noexcept = 0;
  /// One interface period commanding the axes that put the virtual TCP at `x_m` (the tool's
  /// orientation at the last reset held). RT-safe.
  virtual void cycle_tcp(const Vec3& x_m) noexcept = 0;
  /// Tares the sensor so that a reading of `offset` (base axes, at the current pose) reads zero.
  virtual void tare(const Vec6& offset) noexcept = 0;
  /// The true TCP position (base frame), for placing an object under it.
  virtual Vec3 tcp_position() noexcept = 0;
};

}  // namespace motion::control
