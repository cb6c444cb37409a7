#pragma once

#include <cstdint>

#include "drivers/process_image.hpp"

namespace motion::drivers::cia402 {

/// Object indices of the mode objects.
inline constexpr std::uint16_t kModesOfOperation = 0x6060;         ///< INTEGER8, written by the master
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;  ///< INTEGER8, reported by the drive

/// True for the cyclic synchronous modes this project drives (CSP 8, CSV 9, CST 10). RT-safe.
bool is_cyclic_mode(std::int8_t raw) noexcept;

/// Decodes a raw 6060h/6061h value; anything but CSP/CSV/CST is kNone. RT-safe.
OperatingMode decode_mode(std::int8_t raw) noexcept;

/// "csp", "csv", "cst" or "none", for logs and config.
const char* mode_name(OperatingMode mode) noexcept;

/// A mode switch, prepared outside the cycle and performed inside it.
/// prepare() (non-RT, throws std::invalid_argument for a non-cyclic mode) arms the switch;
/// step() runs every cycle: it returns the 6060h value to send and reports when the drive's
/// 6061h shows the new mode. The switch is performed only when the drive is not producing
/// torque under a mode it has not confirmed, so the cycle keeps the old targets until then.
class ModeSwitch {
 public:
  explicit ModeSwitch(OperatingMode initial = OperatingMode::kCyclicSyncTorque) noexcept
      : active_(initial), requested_(initial) {}

  /// Arms a switch to `mode`. Non-RT.
  void prepare(OperatingMode mode);

  enum class Step : std::uint8_t { kIdle, kPending, kDone };

  /// Called once per cycle with the drive's 6061h. `out_mode` is the 6060h to send. RT-safe.
  Step step(OperatingMode display, OperatingMode& out_mode) noexcept;

  /// The mode the cycle must compute targets for: the confirmed one. RT-safe.
  OperatingMode active() const noexcept { return active_; }
  OperatingMode requested() const noexcept { return requested_; }
  bool pending() const noexcept { return active_ != requested_; }

 private:
  OperatingMode active_;
  OperatingMode requested_;
};

}  // namespace motion::drivers::cia402
