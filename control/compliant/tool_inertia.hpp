#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "control/compliant/least_squares.hpp"
#include "control/models/spatial.hpp"

namespace motion::control {

using Mat63 = Eigen::Matrix<double, 6, 3>;

/// The tool's inertia as the compliant sensor sees it in free space: the quasi-static
/// displacement of the TCP (the reference scheme's s_af) under the flange's acceleration,
///   ŝ_af = s₀ + G ẍ_a,
/// s₀ the displacement at rest (the weight), G = −C (m I; m [r_c]× …) the compliance times the
/// tool's mass and its moments, as one 6×3 map. What the pose-based force law subtracts from
/// the sensed displacement so that only the contact is regulated (eq. 4).
struct ToolInertia {
  Vec6 rest = Vec6::Zero();
  Mat63 acceleration_gain = Mat63::Zero();
  /// Half-width (samples) of the window the model was identified over. The model is
  /// quasi-static, so it only holds for the acceleration averaged over that window
  /// (WindowedAcceleration): fed the raw second difference it would turn the arm's vibration
  /// above the mount's modes into a force that is not there.
  int span = 5;

  /// ŝ_af for an arm acceleration (m/s², base axes). RT-safe.
  Vec6 predict(const Vec3& arm_acceleration_m_s2) const noexcept { return rest + acceleration_gain * arm_acceleration_m_s2; }
  /// The mass the z column implies, −G_zz / c_z, for a sensor compliance c_z along z (m/N):
  /// the TCP below the compliance centre moves along z only by translation.
  double mass_along_z(double compliance_z_m_n) const noexcept { return -acceleration_gain(2, 2) / compliance_z_m_n; }
};

/// Largest window half-width WindowedAcceleration holds.
inline constexpr int kMaxAccelerationSpan = 16;

/// The arm's acceleration averaged over a triangular window of half-width `span` that ends
/// now: (x(k) − 2 x(k−h) + x(k−2h)) / (hT)², h = span — the causal form of what
/// fit_tool_inertia() regressed on, `span` samples late. RT-safe, allocation-free.
class WindowedAcceleration {
 public:
  /// `span` is clamped to 1 … kMaxAccelerationSpan.
  WindowedAcceleration(int span, double period_s) noexcept;
  /// Fills the history with a pose at rest. RT-safe.
  void reset(const Vec3& x_m) noexcept;
  /// Adds x_a(k), returns the windowed acceleration. RT-safe.
  Vec3 update(const Vec3& x_m) noexcept;

 private:
  int span_;
  double period_s_;
  int head_ = 0;
  std::array<Vec3, 2 * kMaxAccelerationSpan + 1> ring_{};
};

struct ToolInertiaFit {
  FitStatus status = FitStatus::kShapeMismatch;
  double condition_number = 0.0;
  double max_condition = kDefaultMaxCondition;
  double rms_residual = 0.0;  ///< what the quasi-static model leaves (the mount's own oscillation, noise)
  std::optional<ToolInertia> inertia;
  std::string describe() const;
};

/// Least squares of the displacement on [1, ẍ_a] over a free-space run (arm poses 3×N and
/// sensed displacements 6×N at period T). The acceleration is the central second difference
/// over ±`span` samples, which is ẍ_a averaged with a triangular window of half-width `span`;
/// the displacement is averaged with the same window, so both sides of the regression see the
/// same smoothing. Refuses a run that does not accelerate the arm along every axis.
ToolInertiaFit fit_tool_inertia(const Eigen::MatrixXd& arm_m, const Eigen::MatrixXd& displacement, double period_s,
                                int span, double max_condition = kDefaultMaxCondition);

}  // namespace motion::control
