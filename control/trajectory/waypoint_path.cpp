#include "control/trajectory/waypoint_path.hpp"

#include <algorithm>
#include <utility>
#include <cmath>

namespace motion::control {
namespace {

double poly(const double* c, int degree, double x) noexcept {
  double y = c[degree];
  for (int k = degree - 1; k >= 0; --k) y = y * x + c[k];
  return y;
}

/// Max |p(x)| on [0, T] for a polynomial p of degree ≤ 4, whose derivative's real roots in
/// [0, T] are found by bisection between the derivative's own extrema (recursively).
double max_abs(const double* c, int degree, double T) noexcept;

/// Roots of p (degree ≤ 3) in [0, T], appended to `roots`; returns their number.
int roots_in(const double* c, int degree, double T, double* roots) noexcept {
  if (degree <= 0) return 0;
  if (degree == 1) {
    if (c[1] == 0.0) return 0;
    const double x = -c[0] / c[1];
    if (x >= 0.0 && x <= T) {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  // Split [0, T] at the derivative's roots: p is monotonic in between, so bisect sign changes.
  double d[4] = {};
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
  double cuts[5];
  int m = 0;
  cuts[m++] = 0.0;
  double inner[3];
  const int ni = roots_in(d, degree - 1, T, inner);
  for (int a = 1; a < ni; ++a) {  // at most three roots: insertion sort
    for (int b = a; b > 0 && inner[b] < inner[b - 1]; --b) std::swap(inner[b], inner[b - 1]);
  }
  for (int k = 0; k < ni; ++k) cuts[m++] = inner[k];
  cuts[m++] = T;
  int found = 0;
  for (int k = 0; k + 1 < m; ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    double flo = poly(c, degree, lo), fhi = poly(c, degree, hi);
    if (flo == 0.0) {
      roots[found++] = lo;
      continue;
    }
    if ((flo < 0.0) == (fhi < 0.0)) continue;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double fm = poly(c, degree, mid);
      if ((fm < 0.0) == (flo < 0.0)) {
        lo = mid;
        flo = fm;
      } else {
        hi = mid;
      }
    }
    roots[found++] = 0.5 * (lo + hi);
  }
  return found;
}

double max_abs(const double* c, int degree, double T) noexcept {
  double best = std::max(std::abs(poly(c, degree, 0.0)), std::abs(poly(c, degree, T)));
  if (degree <= 1) return best;
  double d[5] = {};
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
  double roots[4];
  const int n = roots_in(d, degree - 1, T, roots);
  for (int k = 0; k < n; ++k) best = std::max(best, std::abs(poly(c, degree, roots[k])));
  return best;
}

}  // namespace

PlanStatus WaypointPath::plan(const JointVector* points, const double* times, int count,
                              const JointLimits& limits) noexcept {
  count_ = 0;
  if (count < 2 || count > kMaxWaypoints || points == nullptr || times == nullptr) return PlanStatus::kInvalidInput;
  const Eigen::Index n = points[0].size();
  if (n == 0 || limits.velocity.size() != n || limits.acceleration.size() != n || limits.jerk.size() != n) {
    return PlanStatus::kInvalidInput;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (const double l : {limits.velocity[i], limits.acceleration[i], limits.jerk[i]}) {
      if (!std::isfinite(l) || l <= 0.0) return PlanStatus::kInvalidLimits;
    }
  }
  for (int k = 0; k < count; ++k) {
    if (points[k].size() != n || !points[k].allFinite() || !std::isfinite(times[k])) return PlanStatus::kInvalidInput;
    if (k > 0 && !(times[k] > times[k - 1])) return PlanStatus::kInvalidInput;
  }
  n_ = n;
  peak_v_.setZero(n);
  peak_a_.setZero(n);
  peak_j_.setZero(n);
  for (int k = 0; k < count; ++k) times_[k] = times[k];

  for (Eigen::Index i = 0; i < n; ++i) {
    // Waypoint velocities: mean of the neighbouring slopes, zero at the ends and at reversals.
    std::array<double, kMaxWaypoints> vel{};
    for (int k = 1; k + 1 < count; ++k) {
      const double s0 = (points[k][i] - points[k - 1][i]) / (times[k] - times[k - 1]);
      const double s1 = (points[k + 1][i] - points[k][i]) / (times[k + 1] - times[k]);
      vel[k] = (s0 > 0.0) == (s1 > 0.0) && s0 != 0.0 && s1 != 0.0 ? 0.5 * (s0 + s1) : 0.0;
    }
    for (int k = 0; k + 1 < count; ++k) {
      const double T = times[k + 1] - times[k];
      const double p0 = points[k][i], p1 = points[k + 1][i];
      const double v0 = vel[k], v1 = vel[k + 1];
      // Quintic with p, v given and a = 0 at both ends.
      const double h = p1 - p0;
      Coefficients& c = coef_[k][i];
      c[0] = p0;
      c[1] = v0;
      c[2] = 0.0;
      c[3] = (20.0 * h - (8.0 * v1 + 12.0 * v0) * T) / (2.0 * T * T * T);
      c[4] = (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T) / (2.0 * T * T * T * T);
      c[5] = (12.0 * h - 6.0 * (v1 + v0) * T) / (2.0 * T * T * T * T * T);
      const double dv[5] = {c[1], 2 * c[2], 3 * c[3], 4 * c[4], 5 * c[5]};
      const double da[4] = {dv[1], 2 * dv[2], 3 * dv[3], 4 * dv[4]};
      const double dj[3] = {da[1], 2 * da[2], 3 * da[3]};
      peak_v_[i] = std::max(peak_v_[i], max_abs(dv, 4, T));
      peak_a_[i] = std::max(peak_a_[i], max_abs(da, 3, T));
      peak_j_[i] = std::max(peak_j_[i], max_abs(dj, 2, T));
    }
  }
  count_ = count;
  const double slack = 1.0 + kLimitTolerance;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (peak_v_[i] > limits.velocity[i] * slack || peak_a_[i] > limits.acceleration[i] * slack ||
        peak_j_[i] > limits.jerk[i] * slack) {
      count_ = 0;
      return PlanStatus::kExceedsLimits;
    }
  }
  return PlanStatus::kOk;
}

int WaypointPath::segment_at(double t) const noexcept {
  int k = 0;
  while (k + 2 < count_ && t >= times_[k + 1]) ++k;
  return k;
}

void WaypointPath::sample(double t, JointReference& out) const noexcept {
  out.position.resize(n_);
  out.velocity.resize(n_);
  out.acceleration.resize(n_);
  if (count_ == 0) return;
  t = std::clamp(t, times_[0], times_[count_ - 1]);
  const int k = segment_at(t);
  const double x = t - times_[k];
  for (Eigen::Index i = 0; i < n_; ++i) {
    const Coefficients& c = coef_[k][i];
    out.position[i] = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
    out.velocity[i] = c[1] + x * (2 * c[2] + x * (3 * c[3] + x * (4 * c[4] + x * 5 * c[5])));
    out.acceleration[i] = 2 * c[2] + x * (6 * c[3] + x * (12 * c[4] + x * 20 * c[5]));
  }
}

void WaypointPath::sample_jerk(double t, JointVector& jerk) const noexcept {
  jerk.resize(n_);
  if (count_ == 0) return;
  t = std::clamp(t, times_[0], times_[count_ - 1]);
  const int k = segment_at(t);
  const double x = t - times_[k];
  for (Eigen::Index i = 0; i < n_; ++i) {
    const Coefficients& c = coef_[k][i];
    jerk[i] = 6 * c[3] + x * (24 * c[4] + x * 60 * c[5]);
  }
}

}  // namespace motion::control
