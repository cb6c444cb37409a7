#pragma once

#include <Eigen/Core>

namespace motion::ident {

/// A second-order Butterworth low-pass run forward and then backward over a whole record
/// (offline): no phase lag at any frequency, magnitude |H(f)|² (fourth order, −6 dB at the
/// cutoff). Each pass starts settled on its first sample, so a record that begins at rest
/// needs no padding; the first and last few time constants are still best discarded.
class ZeroPhaseLowPass {
 public:
  /// Throws std::invalid_argument unless 0 < cutoff < sample rate / 2.
  ZeroPhaseLowPass(double cutoff_hz, double sample_rate_hz);

  /// Filters each column of `x` (samples in rows) in place.
  void apply(Eigen::Ref<Eigen::MatrixXd> x) const;

  double cutoff_hz() const noexcept { return cutoff_hz_; }
  /// Samples a step needs to settle within 0.1 % on one pass: edges this long are transients.
  Eigen::Index settling_samples() const noexcept { return settling_; }

 private:
  void pass(double* x, Eigen::Index n) const;

  double cutoff_hz_;
  double b0_, b1_, b2_, a1_, a2_;
  Eigen::Index settling_;
};

/// Central differences of uniformly sampled columns (h = sample period): first and second
/// derivatives at rows 1..n−2; the end rows copy their neighbours (discard them).
void central_derivatives(const Eigen::MatrixXd& x, double h_s, Eigen::MatrixXd& first, Eigen::MatrixXd& second);

}  // namespace motion::ident
