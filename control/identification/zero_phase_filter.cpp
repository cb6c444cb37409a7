#include "control/identification/zero_phase_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motion::ident {

ZeroPhaseLowPass::ZeroPhaseLowPass(double cutoff_hz, double sample_rate_hz) : cutoff_hz_(cutoff_hz) {
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument("low-pass: the cutoff must lie between 0 and half the sample rate");
  }
  // Bilinear transform with the cutoff pre-warped, so −3 dB per pass lands on cutoff_hz exactly.
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
  b0_ = k * k * norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (k * k - 1.0) * norm;
  a2_ = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
  // A Butterworth pair's envelope decays as e^{−ωc t / √2}; 0.1 % after ln(1000)·√2/ωc.
  settling_ = static_cast<Eigen::Index>(std::ceil(std::log(1000.0) * std::numbers::sqrt2 /
                                                  (2.0 * std::numbers::pi * cutoff_hz) * sample_rate_hz));
}

void ZeroPhaseLowPass::pass(double* x, Eigen::Index n) const {
  if (n == 0) return;
  // Settled on the first sample: with unit DC gain a constant input passes unchanged.
  double x1 = x[0], x2 = x[0], y1 = x[0], y2 = x[0];
  for (Eigen::Index k = 0; k < n; ++k) {
    double& v = x[k];
    const double y = b0_ * v + b1_ * x1 + b2_ * x2 - a1_ * y1 - a2_ * y2;
    x2 = x1;
    x1 = v;
    y2 = y1;
    y1 = y;
    v = y;
  }
}

void ZeroPhaseLowPass::apply(Eigen::Ref<Eigen::MatrixXd> x) const {
  const Eigen::Index n = x.rows();
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    Eigen::VectorXd column = x.col(c);
    pass(column.data(), n);
    column.reverseInPlace();
    pass(column.data(), n);
    column.reverseInPlace();
    x.col(c) = column;
  }
}

void central_derivatives(const Eigen::MatrixXd& x, double h, Eigen::MatrixXd& first, Eigen::MatrixXd& second) {
  const Eigen::Index n = x.rows();
  first = Eigen::MatrixXd::Zero(n, x.cols());
  second = Eigen::MatrixXd::Zero(n, x.cols());
  if (n < 3) return;
  first.middleRows(1, n - 2) = (x.bottomRows(n - 2) - x.topRows(n - 2)) / (2.0 * h);
  second.middleRows(1, n - 2) = (x.bottomRows(n - 2) - 2.0 * x.middleRows(1, n - 2) + x.topRows(n - 2)) / (h * h);
  first.row(0) = first.row(1);
  first.row(n - 1) = first.row(n - 2);
  second.row(0) = second.row(1);
  second.row(n - 1) = second.row(n - 2);
}

}  // namespace motion::ident
