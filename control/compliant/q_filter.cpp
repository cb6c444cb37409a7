#include "control/compliant/q_filter.hpp"

#include <cmath>

namespace motion::control {

namespace {

/// One pass of a second-order Butterworth low-pass (bilinear transform, pre-warped) over `x`,
/// started in the steady state of its first sample.
Eigen::VectorXd butterworth_pass(const Eigen::VectorXd& x, double cutoff_hz, double period_s) {
  const double k = std::tan(M_PI * cutoff_hz * period_s);
  const double q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + q * k + k * k);
  const double b0 = k * k * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (k * k - 1.0) * norm, a2 = (1.0 - q * k + k * k) * norm;
  Eigen::VectorXd y(x.size());
  // Direct form II transposed, its state set for a constant input x(0) (unit DC gain).
  double s1 = x[0] * (1.0 - b0), s2 = x[0] * (b2 - a2);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double out = b0 * x[i] + s1;
    s1 = b1 * x[i] - a1 * out + s2;
    s2 = b2 * x[i] - a2 * out;
    y[i] = out;
  }
  return y;
}

}  // namespace

Eigen::MatrixXd zero_phase_lowpass(const Eigen::MatrixXd& x, double cutoff_hz, double period_s) {
  const Eigen::Index n = x.cols();
  if (n == 0 || !(cutoff_hz > 0.0) || cutoff_hz >= 0.5 / period_s) return x;
  // Extend each end by a few time constants of the filter so its start-up stays outside.
  const Eigen::Index pad = std::min<Eigen::Index>(n, static_cast<Eigen::Index>(std::ceil(3.0 / (cutoff_hz * period_s))));
  Eigen::MatrixXd out(x.rows(), n);
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    Eigen::VectorXd ext(n + 2 * pad);
    ext.head(pad).setConstant(x(r, 0));
    ext.segment(pad, n) = x.row(r).transpose();
    ext.tail(pad).setConstant(x(r, n - 1));
    Eigen::VectorXd forward = butterworth_pass(ext, cutoff_hz, period_s);
    Eigen::VectorXd backward = butterworth_pass(forward.reverse(), cutoff_hz, period_s).reverse();
    out.row(r) = backward.segment(pad, n).transpose();
  }
  return out;
}

}  // namespace motion::control
