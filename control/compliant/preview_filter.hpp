#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/compliant/least_squares.hpp"
#include "control/types.hpp"

namespace motion::control {

/// A linear filter on a desired trajectory's past and future samples (the reference scheme's eq. 10;
/// eq. 5 is the case without past samples):
///   x_d(k) = x_t(k) + Σ_{i=−n₁..n₂, i≠0} K_i (x_t(k+i) − x_t(k)),   K_i p×p,
/// the difference form keeping the static gain at one. The robot level's feedforward (q_d → q_c,
/// n₁ = 0, n₂ = 30) and the end-effector level's learned filter (x_t → x_d) both have this form.
struct PreviewFilter {
  int past = 0;                     ///< n₁ ≥ 0
  int future = 0;                   ///< n₂ ≥ 0
  std::vector<Eigen::MatrixXd> gain;  ///< K_{−n₁} … K_{−1}, K_1 … K_{n₂}: n₁ + n₂ matrices, p×p

  Eigen::Index dimension() const { return gain.empty() ? 0 : gain.front().rows(); }
  /// The identity filter (x_d = x_t) of dimension p.
  static PreviewFilter identity(Eigen::Index p, int past, int future);

  /// The filtered sequence (p×N); beyond the ends x_t is held at its first and last samples
  /// (a path starts and ends at rest). Set-up code. An empty filter passes x_t through.
  Eigen::MatrixXd apply(const Eigen::MatrixXd& x_t) const;

  /// One output sample from a window of n₁ + 1 + n₂ columns, x_t(k − n₁) … x_t(k + n₂), into
  /// `out` (resized within its fixed capacity). RT-safe, allocation-free for p ≤ kMaxJoints.
  void apply_window(const Eigen::Ref<const Eigen::MatrixXd>& window, JointVector& out) const noexcept;
};

/// Pairs of a desired trajectory and the command that makes the robot follow it (from the
/// iterative learning), p×N each.
struct FilterRecord {
  Eigen::MatrixXd desired;
  Eigen::MatrixXd command;
};

struct FilterFit {
  FitStatus status = FitStatus::kShapeMismatch;
  double condition_number = 0.0;
  double max_condition = kDefaultMaxCondition;
  double rms_residual = 0.0;
  std::optional<PreviewFilter> filter;
  std::string describe() const;
};

/// K_i by least squares of command(k) − desired(k) on desired(k+i) − desired(k) over every
/// sample of every record (ends held as in apply()). Refuses, with no filter, when the
/// regressor's condition number exceeds `max_condition` — a set of paths that does not excite
/// every direction and tap.
FilterFit fit_preview_filter(const std::vector<FilterRecord>& records, int past, int future,
                             double max_condition = kDefaultMaxCondition);

/// fit_preview_filter() of each axis on its own: diagonal K_i, every axis's command from its
/// own desired trajectory. Refused when any axis's fit is (the worst condition number).
FilterFit fit_preview_filter_per_axis(const std::vector<FilterRecord>& records, int past, int future,
                                      double max_condition = kDefaultMaxCondition);

}  // namespace motion::control
