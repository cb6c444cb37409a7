#include "drivers/cia402/operating_mode.hpp"

#include <stdexcept>

namespace motion::drivers::cia402 {

bool is_cyclic_mode(std::int8_t raw) noexcept { return raw >= 8 && raw <= 10; }

OperatingMode decode_mode(std::int8_t raw) noexcept {
  return is_cyclic_mode(raw) ? static_cast<OperatingMode>(raw) : OperatingMode::kNone;
}

const char* mode_name(OperatingMode mode) noexcept {
  switch (mode) {
    case OperatingMode::kCyclicSyncPosition: return "csp";
    case OperatingMode::kCyclicSyncVelocity: return "csv";
    case OperatingMode::kCyclicSyncTorque: return "cst";
    case OperatingMode::kNone: return "none";
  }
  return "none";
}

void ModeSwitch::prepare(OperatingMode mode) {
  if (!is_cyclic_mode(static_cast<std::int8_t>(mode))) {
    throw std::invalid_argument("cia402: only CSP (8), CSV (9) and CST (10) can be selected");
  }
  requested_ = mode;
}

ModeSwitch::Step ModeSwitch::step(OperatingMode display, OperatingMode& out_mode) noexcept {
  out_mode = requested_;
  if (active_ == requested_) return Step::kIdle;
  if (display != requested_) return Step::kPending;
  active_ = requested_;
  return Step::kDone;
}

}  // namespace motion::drivers::cia402
