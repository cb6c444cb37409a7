#pragma once

#include <cstdint>

#include "drivers/cia402/drive_state.hpp"

namespace motion::drivers::cia402 {

/// Drive side of the CiA 402 power state machine, as a simulated drive implements it.
/// Transition numbers in comments follow CiA 402. All members are RT-safe.
class DeviceStateMachine {
 public:
  /// Applies the controlword of this cycle.
  DriveState on_controlword(std::uint16_t cw) noexcept;

  /// Power-up self test finished (transition 1).
  void power_up_done() noexcept;
  /// A fault was detected (transition 13).
  void raise_fault() noexcept;
  /// The fault reaction (e.g. braking) finished (transition 14).
  void fault_reaction_done() noexcept;
  /// The quick-stop ramp finished (quick stop option 2: then Switch On Disabled, transition 12).
  void quick_stop_done() noexcept;

  DriveState state() const noexcept { return state_; }
  /// Statusword with the state bits, voltage-enabled and remote, plus `extra` (e.g. target reached).
  std::uint16_t statusword(std::uint16_t extra = 0) const noexcept;
  /// True while the power stage produces torque.
  bool power_stage_on() const noexcept;

 private:
  DriveState state_ = DriveState::kNotReadyToSwitchOn;
  std::uint16_t last_controlword_ = 0;
};

}  // namespace motion::drivers::cia402
