#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/identification/fourier_excitation.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/models/chain_model.hpp"
#include "tools/motion-ident/record_csv.hpp"
#include "tools/motion-ident/sensed_bus.hpp"

namespace motion::ident_tool {

/// How the simulated drives measure: `kNone` is exact (a 2^50-count encoder, the applied torque,
/// no delay); `kRealistic` is a 17-bit encoder, a torque reading with white noise
/// (`noise_fraction` of the rated torque, 1σ) and a bias of `bias_fraction` of it, and one cycle
/// of bus delay.
enum class Noise : std::uint8_t { kNone, kRealistic };

/// Whole cycles between a drive's sample and the master's receipt: one on a realistic bus (the
/// inputs latched at the previous cycle's SYNC), none on the exact machine.
constexpr int bus_delay_cycles(Noise noise) noexcept { return noise == Noise::kRealistic ? 1 : 0; }

struct MachineSetup {
  const control::ChainModel* plant = nullptr;  ///< the truth: the simulated arm, its <dynamics> as friction
  const control::ChainModel* model = nullptr;  ///< the controller's model (its friction fed forward)
  Noise noise = Noise::kNone;
  double noise_fraction = 0.005;
  double bias_fraction = 0.01;
  std::uint64_t seed = 1;        ///< the drives: which sign each torque bias has
  std::uint64_t noise_seed = 1;  ///< this run's noise sequence
  rt::Nanos period_ns = rt::kNanosPerMilli;
  int substeps = 5;
  /// Computed torque's poles (Kp = ωn², Kd = 2ζωn), as the shipped UR5 example (ur5_ctc.yaml).
  control::CtcAxisGains gains{40.0, 1.0};
  bool ctc_integral = false;  ///< computed torque with the integral (CtcConfig::integral)
  control::JointVector acceleration_limit_rad_s2;  ///< the group's own (also its stop ramp)
  double following_error_limit_rad = 0.1;
  /// Per axis where larger (0: the limit above): a derived study limit (tracking_gains.hpp).
  std::array<double, control::kMaxJoints> following_error_rad{};
  double move_to_start_s = 2.0;  ///< the move to the series' start takes at least this long
};

/// What one run through the cycle gave.
struct CycleRun {
  std::vector<RecordedCycle> cycles;  ///< every cycle, from the first
  std::vector<double> rms_error_rad;  ///< per axis over the series' cycles only (source excitation)
  double max_error_rad = 0.0;         ///< largest |reference − position| while tracking, any axis
  std::array<double, drivers::kMaxAxes> torque_bias_nm{};  ///< what the torque readings carried
  double seconds = 0.0;  ///< simulated time
};

/// Runs `periods` periods of `excitation` on a simulated bus carrying `setup.plant`, with the
/// daemon's own axis group and motion cycle on simulated time, `setup.law` on `setup.model`:
/// enable, then one excitation command: a quintic move from rest at the zero position to the
/// series' start, then the series itself, sampled in closed form by the group's reference
/// generator for `periods` periods. The series is checked against the group's limits first
/// (control::check_series, as the command server checks a command). Every cycle is recorded.
/// Throws std::runtime_error if the series leaves the limits, the group faults (naming the
/// event) or refuses the command.
CycleRun run_on_cycle(const MachineSetup& setup, const ident::FourierExcitation& excitation, int periods);

}  // namespace motion::ident_tool
