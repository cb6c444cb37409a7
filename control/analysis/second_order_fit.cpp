#include "control/analysis/second_order_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace motion::control {

double second_order_step(double t, double wn, double zeta) noexcept {
  if (t <= 0.0) return 0.0;
  const double d = 1.0 - zeta * zeta;
  // Only a hair around ζ = 1 takes the critical form (the others lose accuracy as 1/√|d|, still
  // 1e-11 at this edge), so a derivative taken across ζ = 1 still sees ζ.
  if (std::abs(d) < 1e-10) return 1.0 - std::exp(-wn * t) * (1.0 + wn * t);
  if (d > 0.0) {
    const double wd = wn * std::sqrt(d);
    return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(d) * std::sin(wd * t));
  }
  const double r = std::sqrt(-d);
  const double s1 = -wn * (zeta - r), s2 = -wn * (zeta + r);
  return 1.0 - (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
}

namespace {

using Params = Eigen::Vector3d;  // ωn, ζ, gain

double residuals(const double* t, const double* y, std::size_t n, const Params& p, Eigen::VectorXd& r) {
  for (std::size_t k = 0; k < n; ++k) {
    r[static_cast<Eigen::Index>(k)] = p[2] * second_order_step(t[k], p[0], p[1]) - y[k];
  }
  return r.squaredNorm();
}

Params initial_guess(const double* t, const double* y, std::size_t n) {
  const double final = y[n - 1];
  std::size_t peak = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(y[k]) > std::abs(y[peak])) peak = k;
  }
  const double overshoot = final != 0.0 ? y[peak] / final - 1.0 : 0.0;
  if (overshoot > 1e-3 && t[peak] > 0.0) {
    const double l = std::log(overshoot);
    const double zeta = -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
    return {std::numbers::pi / (t[peak] * std::sqrt(1.0 - zeta * zeta)), zeta, final};
  }
  // No overshoot: about critically damped; the step reaches 1 − 2/e ≈ 26 % at ωn t = 1.
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(y[k]) >= 0.264 * std::abs(final) && t[k] > 0.0) return {1.0 / t[k], 1.0, final};
  }
  return {1.0, 1.0, final};
}

}  // namespace

SecondOrderFit fit_second_order_step(const double* t, const double* y, std::size_t n) {
  SecondOrderFit fit;
  if (n < 4) return fit;
  const auto rows = static_cast<Eigen::Index>(n);
  Params p = initial_guess(t, y, n);
  Eigen::VectorXd r(rows), r_plus(rows), r_minus(rows);
  Eigen::MatrixXd jac(rows, 3);
  double cost = residuals(t, y, n, p, r);
  double lambda = 1e-3;
  for (int it = 0; it < 200; ++it) {
    for (int c = 0; c < 3; ++c) {
      const double h = 1e-7 * std::max(1.0, std::abs(p[c]));
      Params a = p, b = p;
      a[c] += h;
      b[c] -= h;
      residuals(t, y, n, a, r_plus);
      residuals(t, y, n, b, r_minus);
      jac.col(c) = (r_plus - r_minus) / (2.0 * h);
    }
    const Eigen::Matrix3d jtj = jac.transpose() * jac;
    const Eigen::Vector3d g = jac.transpose() * r;
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix3d a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Params step = a.ldlt().solve(-g);
      Params next = p + step;
      next[0] = std::max(next[0], 1e-6);
      next[1] = std::max(next[1], 1e-6);
      const double next_cost = residuals(t, y, n, next, r_plus);
      if (next_cost < cost) {
        const bool tiny = step.cwiseAbs().maxCoeff() < 1e-12 * (1.0 + p.cwiseAbs().maxCoeff());
        p = next;
        r = r_plus;
        const double gain = cost - next_cost;
        cost = next_cost;
        lambda = std::max(lambda * 0.3, 1e-12);
        improved = true;
        if (tiny || gain <= 1e-15 * cost) fit.converged = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) {
      fit.converged = true;  // no step lowers the cost: a minimum
      break;
    }
    if (fit.converged) break;
  }
  fit.natural_frequency_rad_s = p[0];
  fit.damping_ratio = p[1];
  fit.gain = p[2];
  fit.rms_residual = std::sqrt(cost / static_cast<double>(n));
  return fit;
}

}  // namespace motion::control
