#pragma once

#include <vector>

#include <Eigen/Core>

namespace motion::control {

/// Estimates a whole sequence x(0) … x(N−1) (blocks of size p) from observations that each see
/// a window of it,
///   z_k = Σ_{j=0..w} H_j x(k − j) + v_k,   v_k ~ (0, W_k⁻¹),
/// with the prior x ~ (0, λ⁻¹ I): the information form of a Kalman smoother over the window
/// (the inverse Kalman filter). Each observation adds H_jᵀ W H_i to the information matrix Y and
/// H_jᵀ W z to the information vector y; since an observation couples only blocks at most w
/// apart, Y is block-banded and is kept in band storage (p(w+1) − 1 sub-diagonals). solve() is a
/// banded Cholesky factorisation Y = L Lᵀ — the forward sweep is the filter, the back
/// substitution the smoother — in O(N p³ w²) time and O(N p² w) memory; no N×N matrix is ever
/// formed or inverted. Set-up code (allocates at construction only).
class BandedInformationFilter {
 public:
  /// Throws std::invalid_argument unless block_size ≥ 1, blocks ≥ 1, bandwidth_blocks ≥ 0.
  BandedInformationFilter(Eigen::Index block_size, Eigen::Index blocks, Eigen::Index bandwidth_blocks);

  Eigen::Index size() const noexcept { return n_; }
  Eigen::Index block_size() const noexcept { return p_; }
  Eigen::Index bandwidth_blocks() const noexcept { return w_; }

  /// Y = λ I, y = 0. λ > 0 keeps blocks no observation sees at zero.
  void reset(double prior_information);
  /// Adds the observation above at window end `k`. `h` holds H_0 … H_w (rows × p each, fewer
  /// allowed); terms with k − j < 0 or ≥ N are known zero and skipped. `weight` is W (rows × rows,
  /// symmetric positive semi-definite). Throws std::invalid_argument on a shape mismatch.
  void add_observation(Eigen::Index k, const std::vector<Eigen::MatrixXd>& h, const Eigen::VectorXd& z,
                       const Eigen::MatrixXd& weight);
  /// Adds one observation per column k of `z` (window end k), all with the same H_0 … H_w and
  /// W: the blocks H_iᵀ W H_j are formed once, not once per observation. Same as calling
  /// add_observation() for every column.
  void add_stationary_observations(const std::vector<Eigen::MatrixXd>& h, const Eigen::MatrixXd& z,
                                   const Eigen::MatrixXd& weight);
  /// x = Y⁻¹ y by banded Cholesky, as N×p stacked blocks (x(0) first). False (x untouched) when
  /// Y is not numerically positive definite.
  bool solve(Eigen::VectorXd& x);

  /// Y(i, j) for |i − j| within the band, 0 outside it (for checks).
  double information(Eigen::Index i, Eigen::Index j) const noexcept;
  const Eigen::VectorXd& information_vector() const noexcept { return y_; }

 private:
  double& band(Eigen::Index i, Eigen::Index j) noexcept { return band_(i - j, j); }  // i ≥ j
  void check(const std::vector<Eigen::MatrixXd>& h, Eigen::Index rows, const Eigen::MatrixXd& weight) const;
  /// Y(k−i, k−j) += block for the lower triangle (k − i ≥ k − j), skipping blocks outside 0 … N−1.
  void add_block(Eigen::Index k, Eigen::Index i, Eigen::Index j, const Eigen::MatrixXd& block) noexcept;

  Eigen::Index p_, blocks_, w_, n_, kd_;
  Eigen::MatrixXd band_;   // (kd + 1) × n: band_(d, j) = Y(j + d, j)
  Eigen::MatrixXd chol_;   // same layout for L
  Eigen::VectorXd y_, z_;
};

}  // namespace motion::control
