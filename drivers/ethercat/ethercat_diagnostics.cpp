// EthercatBus::fill_diagnostics(): the bus's figures in the backend-neutral block the cycle hands
// to the statistics.
#include <algorithm>

#include "drivers/ethercat/ethercat_bus.hpp"

namespace motion::drivers::ethercat {

void EthercatBus::fill_diagnostics(rt::BusDiagnostics& out) const noexcept {
  out.reported = true;
  out.frames_sent = diag_.frames_sent;
  out.frames_received = diag_.frames_returned;
  out.frames_lost = diag_.frames_lost;
  out.bad_frames = diag_.foreign_frames;
  for (const std::uint64_t n : diag_.bad_frames) out.bad_frames += n;
  out.wkc_errors = diag_.wkc_errors;
  out.max_lost_in_row = diag_.max_lost_in_row;
  out.dc_lock_restarts = diag_.dc_lock_restarts;
  out.slave_count = static_cast<std::uint8_t>(std::min(axis_count_, out.slave_state.size()));
  for (std::size_t i = 0; i < out.slave_count; ++i) {
    out.slave_state[i] = diag_.al_status[i];
    out.slave_state_code[i] = diag_.al_code[i];
  }
  // Without a time base the lock only measures; its samples are still the phase error.
  out.dc = true;
  out.dc_rate_ppm = diag_.rate_ppm;
  out.dc_last_ns = lock_.last_error_ns();
  out.dc_phase_error = lock_.histogram();
}

}  // namespace motion::drivers::ethercat
