#include "control/compliant/information_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motion::control {

BandedInformationFilter::BandedInformationFilter(Eigen::Index block_size, Eigen::Index blocks,
                                                 Eigen::Index bandwidth_blocks)
    : p_(block_size), blocks_(blocks), w_(bandwidth_blocks) {
  if (block_size < 1 || blocks < 1 || bandwidth_blocks < 0) {
    throw std::invalid_argument("information filter: block size and block count must be >= 1, bandwidth >= 0");
  }
  n_ = p_ * blocks_;
  kd_ = std::min<Eigen::Index>(p_ * (w_ + 1) - 1, n_ - 1);
  band_.setZero(kd_ + 1, n_);
  chol_.setZero(kd_ + 1, n_);
  y_.setZero(n_);
  z_.setZero(n_);
}

void BandedInformationFilter::reset(double prior_information) {
  band_.setZero();
  band_.row(0).setConstant(prior_information);
  y_.setZero();
}

void BandedInformationFilter::check(const std::vector<Eigen::MatrixXd>& h, Eigen::Index rows,
                                    const Eigen::MatrixXd& weight) const {
  if (static_cast<Eigen::Index>(h.size()) > w_ + 1 || weight.rows() != rows || weight.cols() != rows) {
    throw std::invalid_argument("information filter: observation window or weight of the wrong size");
  }
  for (const auto& hj : h) {
    if (hj.rows() != rows || hj.cols() != p_) throw std::invalid_argument("information filter: H block of the wrong shape");
  }
}

void BandedInformationFilter::add_block(Eigen::Index k, Eigen::Index i, Eigen::Index j,
                                        const Eigen::MatrixXd& block) noexcept {
  const Eigen::Index bi = k - i;
  const Eigen::Index bj = k - j;
  if (bj < 0 || bi >= blocks_ || bi < bj) return;
  for (Eigen::Index c = 0; c < p_; ++c) {
    for (Eigen::Index r = 0; r < p_; ++r) {
      const Eigen::Index gi = bi * p_ + r;
      const Eigen::Index gj = bj * p_ + c;
      if (gi >= gj) band(gi, gj) += block(r, c);
    }
  }
}

void BandedInformationFilter::add_observation(Eigen::Index k, const std::vector<Eigen::MatrixXd>& h,
                                              const Eigen::VectorXd& z, const Eigen::MatrixXd& weight) {
  check(h, z.size(), weight);
  const auto terms = static_cast<Eigen::Index>(h.size());
  for (Eigen::Index j = 0; j < terms; ++j) {
    const Eigen::Index bj = k - j;
    if (bj < 0 || bj >= blocks_) continue;
    y_.segment(bj * p_, p_) += h[j].transpose() * (weight * z);
    // Y(k − i, k − j) += H_iᵀ W H_j; i ≤ j keeps to the lower triangle.
    for (Eigen::Index i = 0; i <= j; ++i) add_block(k, i, j, h[i].transpose() * weight * h[j]);
  }
}

void BandedInformationFilter::add_stationary_observations(const std::vector<Eigen::MatrixXd>& h, const Eigen::MatrixXd& z,
                                                          const Eigen::MatrixXd& weight) {
  check(h, z.rows(), weight);
  const auto terms = static_cast<Eigen::Index>(h.size());
  std::vector<Eigen::MatrixXd> htw;
  std::vector<std::vector<Eigen::MatrixXd>> blocks(static_cast<std::size_t>(terms));
  for (Eigen::Index j = 0; j < terms; ++j) {
    htw.push_back(h[j].transpose() * weight);
    for (Eigen::Index i = 0; i <= j; ++i) blocks[j].push_back(h[i].transpose() * weight * h[j]);
  }
  for (Eigen::Index k = 0; k < z.cols(); ++k) {
    for (Eigen::Index j = 0; j < terms; ++j) {
      const Eigen::Index bj = k - j;
      if (bj < 0 || bj >= blocks_) continue;
      y_.segment(bj * p_, p_).noalias() += htw[j] * z.col(k);
      for (Eigen::Index i = 0; i <= j; ++i) add_block(k, i, j, blocks[j][i]);
    }
  }
}

double BandedInformationFilter::information(Eigen::Index i, Eigen::Index j) const noexcept {
  if (i < j) std::swap(i, j);
  if (i - j > kd_) return 0.0;
  return band_(i - j, j);
}

bool BandedInformationFilter::solve(Eigen::VectorXd& x) {
  // Y = L Lᵀ column by column; L(i, j) lives at chol_(i − j, j).
  auto l = [this](Eigen::Index i, Eigen::Index j) -> double& { return chol_(i - j, j); };
  for (Eigen::Index j = 0; j < n_; ++j) {
    const Eigen::Index first = std::max<Eigen::Index>(0, j - kd_);
    double d = band_(0, j);
    for (Eigen::Index k = first; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    l(j, j) = ljj;
    const Eigen::Index last = std::min<Eigen::Index>(n_ - 1, j + kd_);
    for (Eigen::Index i = j + 1; i <= last; ++i) {
      double s = band_(i - j, j);
      for (Eigen::Index k = std::max<Eigen::Index>(0, i - kd_); k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s / ljj;
    }
  }
  // Forward sweep L z = y (the filter), then back substitution Lᵀ x = z (the smoother).
  for (Eigen::Index i = 0; i < n_; ++i) {
    double s = y_[i];
    for (Eigen::Index k = std::max<Eigen::Index>(0, i - kd_); k < i; ++k) s -= l(i, k) * z_[k];
    z_[i] = s / l(i, i);
  }
  x.resize(n_);
  for (Eigen::Index i = n_ - 1; i >= 0; --i) {
    double s = z_[i];
    const Eigen::Index last = std::min<Eigen::Index>(n_ - 1, i + kd_);
    for (Eigen::Index k = i + 1; k <= last; ++k) s -= l(k, i) * x[k];
    x[i] = s / l(i, i);
  }
  return true;
}

}  // namespace motion::control
