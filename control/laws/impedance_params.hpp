#pragma once

#include <array>
#include <cstdint>

#include "control/kinematics/kinematics.hpp"

namespace motion::control {

/// The target impedance of one task axis, M_d x̃̈ + B_d x̃̇ + K_d x̃ = F_ext (x̃ = x − x_ref).
/// Translation axes in kg, N s/m, N/m; rotation axes in kg m², N m s/rad, N m/rad.
struct ImpedanceAxis {
  double inertia = 0.0;    ///< M_d > 0
  double damping = 0.0;    ///< B_d > 0
  double stiffness = 0.0;  ///< K_d > 0

  double natural_frequency_rad_s() const noexcept;  ///< √(K_d/M_d)
  double damping_ratio() const noexcept;            ///< B_d / (2√(K_d M_d))
};

/// Discrete-time rule for the target: the sampled loop behaves as the continuous one only when
/// its fastest pole is well inside the period, ρ·T ≤ kMaxPoleTimesPeriod with
/// ρ = max(√(K/M), B/M), an upper bound of the largest pole magnitude of M s² + B s + K
/// (exact for ζ ≤ 1/2 it is √(K/M); for large ζ the fast pole tends to B/M). ρ grows with K and
/// with B, so a ramp between two accepted gain sets never leaves the accepted region.
inline constexpr double kMaxPoleTimesPeriod = 0.1;

/// ρ of the rule above (rad/s).
double fastest_pole_bound_rad_s(const ImpedanceAxis& axis) noexcept;

/// Why a set of impedance parameters or a command was refused (static strings via to_string).
enum class ImpedanceCheck : std::uint8_t {
  kOk = 0,
  kNonFinite = 1,             ///< NaN or Inf
  kNonPositive = 2,           ///< M_d, B_d or K_d ≤ 0
  kTooFastForPeriod = 3,      ///< ρ·T above kMaxPoleTimesPeriod: unstable or distorted when sampled
  kBadAxis = 4,               ///< no such task axis
  kNoSensor = 5,              ///< force targets need a measured wrench
  kRotationAxis = 6,          ///< force targets act on translation axes only
  kBeyondTorqueLimits = 7,    ///< holding the force needs more torque than some joint has
  kForceLoopTooFast = 8,      ///< the stiffness would leave the force loop faster than ωn/5
};

const char* to_string(ImpedanceCheck check) noexcept;

/// Checks one axis against the rule at period T. RT-safe (commands use it in the cycle).
ImpedanceCheck check_axis(const ImpedanceAxis& axis, double period_s) noexcept;

/// Where the external wrench comes from, which decides the apparent inertia.
enum class WrenchSource : std::uint8_t {
  /// A force/torque sensor: the measured F_ext is fed back and cancelled, so the tool's
  /// apparent inertia is M_d (inertia shaping); force targets are possible.
  kMeasured = 0,
  /// No sensor: the tool keeps the arm's own task inertia Λ(q); K_d and B_d act as given, and
  /// the law is passive (Ott's form: the arm's Coriolis terms are compensated on the reference
  /// velocity only). M_d is not used. The sampled loop's rule then has to hold with Λ(q),
  /// which can be far lighter than any M_d (a wrist without rotor inertia): every cycle the
  /// modes of Λ⁻¹K and Λ⁻¹B beyond it are softened to it (SampledGainLimit; telemetry shows
  /// the gains in effect and that they were limited).
  kUnmeasured = 1,
};

/// Set-up parameters of the Cartesian impedance law.
struct ImpedanceConfig {
  /// Task axes in the kinematics' order: x, y, z, then rotations about x, y, z (base frame).
  std::array<ImpedanceAxis, kMaxTaskDim> axis{};
  double period_s = 1e-3;  ///< the control period the rule is checked at, > 0
  WrenchSource wrench_source = WrenchSource::kMeasured;
  JointVector torque_limit_nm;  ///< one per joint, > 0

  /// Singularity damping. The task inertia Λ = (J M⁻¹ Jᵀ)⁻¹ grows without bound towards a
  /// singular pose; in the directions where it would exceed this mass (kg, rotation rows
  /// scaled by characteristic_length_m) it is faded linearly to zero at the singularity, so
  /// no task force and no torque spikes there. +inf turns the damping off. > 0.
  double max_apparent_mass_kg = 100.0;
  double characteristic_length_m = 0.5;  ///< makes rotation rows commensurate, > 0

  /// Posture in the nullspace of the task (joints the task leaves free): a joint-space
  /// spring–damper q̈₀ = ωp²(q_p − q) − 2ζp ωp q̇, projected so that it cannot accelerate the
  /// tool (dynamically consistent projector N = I − J̄J). ωp ≥ 0 (0 leaves the nullspace free
  /// but for the damping), ζp ≥ 0.
  double posture_frequency_rad_s = 5.0;
  double posture_damping_ratio = 1.0;

  /// Force targets: an outer integral loop on the reference of each force axis,
  /// Δ̇ = (ωf / K_d)(F_ext − f_d), x_ref ← x_ref + Δ. Quasi-static rule: ωf ≤ ωn/5 of every
  /// translation axis, so the loop sees the impedance as the spring it settles to and does
  /// not excite its mode. Anti-windup: |Δ| ≤ force_offset_limit_m, |Δ̇| ≤ force_offset_rate_m_s
  /// (also the approach speed before contact), and Δ holds while the torque is clipped.
  double force_bandwidth_rad_s = 2.0;
  double force_offset_limit_m = 0.05;
  double force_offset_rate_m_s = 0.01;

  /// K_d and B_d changes while running are ramped linearly over this time (bumpless), ≥ one
  /// period.
  double gain_ramp_s = 0.2;
};

/// Validates a whole configuration for a task of `task_dim` axes on `dof` joints. Throws
/// std::invalid_argument naming the field, the axis and the rule (e.g. "impedance: axis z:
/// stiffness 1e+07 N/m with inertia 2 kg at period 0.001 s gives rho*T = 2.2 > 0.1").
void validate_impedance_config(const ImpedanceConfig& config, Eigen::Index task_dim, Eigen::Index dof);

/// Name of task axis i ("x", "y", "z", "rx", "ry", "rz").
const char* task_axis_name(Eigen::Index axis) noexcept;

}  // namespace motion::control
