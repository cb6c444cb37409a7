#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_sensors.hpp"

namespace motion::control {

/// The study's scenario: a quintic from (0, 0) to (2π, −π) in 5 s, the arm starting at rest on
/// it (link at q_d(0), motors in the static equilibrium), the law discrete with a zero-order
/// hold, the plant integrated by RK4 with finer substeps, the motor torque saturated. Offline
/// set-up and simulation code (allocates, not for the RT path).
enum class LawKind { kSgc, kSpm, kPba, kBcd, kEgc, kRigidCtc };

inline constexpr LawKind kAllLaws[] = {LawKind::kSgc, LawKind::kSpm, LawKind::kPba,
                                       LawKind::kBcd, LawKind::kEgc, LawKind::kRigidCtc};

const char* law_name(LawKind law) noexcept;

struct ScenarioConfig {
  double stiffness_nm_per_rad = 1000.0;  ///< K1 = K2
  double duration_s = 5.0;
  Vec2 goal_rad{6.283185307179586, -3.141592653589793};
  double control_period_s = 1e-3;        ///< 1 kHz
  double plant_substep_s = 1e-4;         ///< 10 kHz RK4
  double torque_limit_nm = 200.0;        ///< both motors
  double divergence_bound_rad = 1.0;     ///< |q − q_d| beyond this (or non-finite) = diverged
  bool measured = false;                 ///< sensors + observer instead of the true state
  SensorSpec sensors{};
  double observer_bandwidth_rad_s = 500.0;
  /// Measured mode: the observer starts this far off the true state (added to θ̂ and q̂ and to
  /// their rates, on the sides the sensors give), to show that it converges; zero = it starts on
  /// the arm at rest.
  double observer_start_error_rad = 0.0;
  double observer_start_error_rad_s = 0.0;
  bool record = false;                   ///< keep the trace for plots
  /// The rigid baseline reads the link (default: the output a rigid design controls) or the
  /// drive encoder (then it is a collocated PD with feedforward, see the report).
  bool rigid_ctc_on_motor = false;
};

/// The observer's error (estimate − truth) in one cycle, after its correction; zero in ideal mode.
struct EstimateError {
  Vec2 theta = Vec2::Zero();     ///< rad
  Vec2 theta_d = Vec2::Zero();   ///< rad/s
  Vec2 q = Vec2::Zero();         ///< rad
  Vec2 qd = Vec2::Zero();        ///< rad/s
  Vec2 tau_el = Vec2::Zero();    ///< N m
};

struct TraceSample {
  double t_s;
  Vec2 q_ref;
  Vec2 q;
  Vec2 tau;
  EstimateError estimate_error;
};

struct ScenarioResult {
  LawKind law = LawKind::kSgc;
  double stiffness = 0.0;
  Vec2 mse = Vec2::Zero();        ///< mean squared link error over every control cycle of 0–T (rad²)
  double max_torque_nm = 0.0;     ///< max |τ| applied (after the limit, so never above it)
  double max_demanded_torque_nm = 0.0;  ///< max |τ| the law asked for (before the limit)
  double saturated_fraction = 0.0;      ///< fraction of control cycles the limit clipped
  bool diverged = false;
  std::uint32_t needs = 0;        ///< FlexibleQuantity bits the law read
  std::uint32_t sensors = 0;      ///< SensorSet bits it was given (measured mode)
  std::vector<TraceSample> trace;
};

/// The law with its gains by the rules of flexible_gains.hpp for this arm, period and move.
std::unique_ptr<FlexibleController> make_law(LawKind law, const ElasticArm& arm, double control_period_s,
                                              double torque_limit_nm, double move_duration_s = 5.0,
                                              bool rigid_ctc_on_motor = false);

/// Sensors a law gets in measured mode: the fewest that provide what needs() lists.
std::uint32_t sensors_for(LawKind law) noexcept;
std::uint32_t sensors_for(LawKind law, bool rigid_ctc_on_motor) noexcept;
std::string describe_sensors(std::uint32_t sensors);

/// Runs one law on the scenario.
ScenarioResult run_scenario(LawKind law, const ScenarioConfig& config);

}  // namespace motion::control
