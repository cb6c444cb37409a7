#include "control/trajectory/fourier_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace motion::control {

double FourierSeries::base_frequency_rad_s() const noexcept { return 2.0 * std::numbers::pi / period_s; }

void FourierSeries::sample(double t, JointReference& out) const noexcept {
  const Eigen::Index n = dof;
  const double w = base_frequency_rad_s();
  out.position.resize(n);
  out.velocity.setZero(n);
  out.acceleration.setZero(n);
  for (Eigen::Index j = 0; j < n; ++j) out.position[j] = offset_rad[static_cast<std::size_t>(j)];
  for (int l = 1; l <= harmonics; ++l) {
    const double wl = w * l;
    const double s = std::sin(wl * t), c = std::cos(wl * t);
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const double aj = a[jj][static_cast<std::size_t>(l - 1)], bj = b[jj][static_cast<std::size_t>(l - 1)];
      out.position[j] += (aj * s - bj * c) / wl;
      out.velocity[j] += aj * c + bj * s;
      out.acceleration[j] += wl * (bj * c - aj * s);
    }
  }
}

bool FourierSeries::valid() const noexcept {
  if (!(period_s > 0.0) || !std::isfinite(period_s) || dof < 1 || dof > kMaxJoints || harmonics < 1 ||
      harmonics > kMaxHarmonics) {
    return false;
  }
  for (std::size_t j = 0; j < dof; ++j) {
    if (!std::isfinite(offset_rad[j])) return false;
    for (std::size_t l = 0; l < harmonics; ++l) {
      if (!std::isfinite(a[j][l]) || !std::isfinite(b[j][l])) return false;
    }
  }
  return true;
}

bool FourierSeries::at_rest_at_start() const noexcept {
  // q̇(0) = Σ a_l and q̈(0) = ω Σ l b_l; round-off is measured against the terms' own size.
  const double w = base_frequency_rad_s();
  for (std::size_t j = 0; j < dof; ++j) {
    double v = 0.0, acc = 0.0, v_scale = 0.0, acc_scale = 0.0;
    for (std::size_t l = 0; l < harmonics; ++l) {
      const double wl = w * static_cast<double>(l + 1);
      v += a[j][l];
      acc += wl * b[j][l];
      v_scale += std::abs(a[j][l]);
      acc_scale += wl * std::abs(b[j][l]);
    }
    if (std::abs(v) > 1e-12 * v_scale || std::abs(acc) > 1e-12 * acc_scale) return false;
  }
  return true;
}

SeriesCheck check_series(const FourierSeries& s, const JointVector& q_min, const JointVector& q_max,
                         const JointLimits& limits, int samples, int& failing_joint) noexcept {
  failing_joint = -1;
  if (!s.valid() || !s.at_rest_at_start() || samples < 2 || q_min.size() < s.dof || q_max.size() < s.dof ||
      limits.velocity.size() < s.dof || limits.acceleration.size() < s.dof) {
    return SeriesCheck::kInvalid;
  }
  const Eigen::Index n = s.dof;
  const double w = s.base_frequency_rad_s();
  // Bounds of |q̇|, |q̈| and |q⃛| over all t: the derivatives' moduli summed over the harmonics.
  JointVector d1 = JointVector::Zero(n), d2 = JointVector::Zero(n), d3 = JointVector::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int l = 1; l <= s.harmonics; ++l) {
      const auto jj = static_cast<std::size_t>(j), ll = static_cast<std::size_t>(l - 1);
      const double amp = std::hypot(s.a[jj][ll], s.b[jj][ll]), wl = w * l;
      d1[j] += amp;
      d2[j] += wl * amp;
      d3[j] += wl * wl * amp;
    }
  }
  JointVector lo = JointVector::Constant(n, std::numeric_limits<double>::infinity());
  JointVector hi = -lo, vmax = JointVector::Zero(n), amax = JointVector::Zero(n);
  JointReference r;
  for (int k = 0; k < samples; ++k) {
    s.sample(s.period_s * k / samples, r);
    lo = lo.cwiseMin(r.position);
    hi = hi.cwiseMax(r.position);
    vmax = vmax.cwiseMax(r.velocity.cwiseAbs());
    amax = amax.cwiseMax(r.acceleration.cwiseAbs());
  }
  const double half_step = 0.5 * s.period_s / samples;
  const auto fail = [&](Eigen::Index j, SeriesCheck why) {
    failing_joint = static_cast<int>(j);
    return why;
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    if (lo[j] - half_step * d1[j] < q_min[j] || hi[j] + half_step * d1[j] > q_max[j]) return fail(j, SeriesCheck::kPosition);
    if (vmax[j] + half_step * d2[j] > limits.velocity[j]) return fail(j, SeriesCheck::kVelocity);
    if (amax[j] + half_step * d3[j] > limits.acceleration[j]) return fail(j, SeriesCheck::kAcceleration);
  }
  return SeriesCheck::kOk;
}

}  // namespace motion::control
