#pragma once

#include <Eigen/Core>

#include "control/trajectory/fourier_series.hpp"
#include "control/types.hpp"

namespace motion::ident {

/// A periodic excitation, a finite Fourier series per joint (Swevers et al.):
///   q_j(t) = q0_j + Σ_{l=1..L} a_jl/(l ω) sin(l ω t) − b_jl/(l ω) cos(l ω t),   ω = 2π/T,
/// so q̇_j = Σ a_jl cos(l ω t) + b_jl sin(l ω t). Periodic data average out noise, and the
/// trajectory's spectrum is known, so q̇ and q̈ can be filtered without touching it.
struct FourierExcitation {
  double period_s = 10.0;
  Eigen::MatrixXd a;  ///< dof × L, velocity amplitudes (rad/s)
  Eigen::MatrixXd b;  ///< dof × L
  control::JointVector offset_rad;  ///< q0

  Eigen::Index dof() const noexcept { return a.rows(); }
  int harmonics() const noexcept { return static_cast<int>(a.cols()); }
  double base_frequency_rad_s() const noexcept;

  /// The state at t (any t: the series repeats). Allocation-free.
  void sample(double t_s, control::JointVector& q, control::JointVector& qd, control::JointVector& qdd) const noexcept;

  /// Sets each joint's last harmonic so that q̇(0) = 0 and q̈(0) = 0: the excitation starts and
  /// ends every period at rest, where a move from standstill can join it.
  void make_rest_at_start() noexcept;

  /// The same series as the fixed-capacity value the cycle plays (control::FourierSeries).
  /// Throws std::invalid_argument above kMaxJoints joints or control::kMaxHarmonics harmonics.
  control::FourierSeries series() const;
};

}  // namespace motion::ident
