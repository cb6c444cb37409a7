#include "control/compliant/tool_inertia.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {

WindowedAcceleration::WindowedAcceleration(int span, double period_s) noexcept
    : span_(std::clamp(span, 1, kMaxAccelerationSpan)), period_s_(period_s) {}

void WindowedAcceleration::reset(const Vec3& x_m) noexcept { ring_.fill(x_m); }

Vec3 WindowedAcceleration::update(const Vec3& x_m) noexcept {
  const int size = static_cast<int>(ring_.size());
  head_ = (head_ + 1) % size;
  ring_[static_cast<std::size_t>(head_)] = x_m;
  const Vec3& mid = ring_[static_cast<std::size_t>((head_ - span_ + size) % size)];
  const Vec3& old = ring_[static_cast<std::size_t>((head_ - 2 * span_ + 2 * size) % size)];
  const double h = span_ * period_s_;
  return (x_m - 2.0 * mid + old) / (h * h);
}

std::string ToolInertiaFit::describe() const {
  return motion::control::describe(status, condition_number, max_condition);
}

ToolInertiaFit fit_tool_inertia(const Eigen::MatrixXd& arm_m, const Eigen::MatrixXd& displacement, double period_s,
                                int span, double max_condition) {
  ToolInertiaFit out;
  out.max_condition = max_condition;
  const Eigen::Index n = arm_m.cols();
  if (arm_m.rows() != 3 || displacement.rows() != 6 || displacement.cols() != n || span < 1 || !(period_s > 0.0)) {
    return out;
  }
  const Eigen::Index rows = n - 2 * span;
  if (rows < 4) {
    out.status = FitStatus::kTooFewSamples;
    return out;
  }
  const double h = span * period_s;
  const double norm = static_cast<double>(span) * span;
  Eigen::MatrixXd phi(rows, 4);
  Eigen::MatrixXd target(rows, 6);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Eigen::Index k = r + span;
    phi(r, 0) = 1.0;
    phi.block<1, 3>(r, 1) = ((arm_m.col(k + span) - 2.0 * arm_m.col(k) + arm_m.col(k - span)) / (h * h)).transpose();
    Vec6 s = Vec6::Zero();
    for (int j = -span + 1; j < span; ++j) s += (span - std::abs(j)) / norm * displacement.col(k + j);
    target.row(r) = s.transpose();
  }
  const LeastSquaresSolution ls = solve_least_squares(phi, target, max_condition);
  out.status = ls.status;
  out.condition_number = ls.condition_number;
  if (ls.status != FitStatus::kOk) return out;
  out.rms_residual = ls.rms_residual;
  ToolInertia t;
  t.span = span;
  t.rest = ls.theta.row(0).transpose();
  t.acceleration_gain = ls.theta.bottomRows(3).transpose();
  out.inertia = t;
  return out;
}

}  // namespace motion::control
