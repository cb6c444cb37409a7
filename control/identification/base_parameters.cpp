#include "control/identification/base_parameters.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include <Eigen/QR>

namespace motion::ident {

BaseParameters::BaseParameters(Eigen::Index full_size, std::vector<Eigen::Index> independent,
                               std::vector<Eigen::Index> dependent, Eigen::MatrixXd beta)
    : full_size_(full_size), independent_(std::move(independent)), dependent_(std::move(dependent)), beta_(std::move(beta)) {
  const auto r = static_cast<Eigen::Index>(independent_.size());
  if (beta_.rows() != r || beta_.cols() != static_cast<Eigen::Index>(dependent_.size()) ||
      r + beta_.cols() != full_size_) {
    throw std::invalid_argument("base parameters: sizes do not add up");
  }
  map_ = Eigen::MatrixXd::Zero(r, full_size_);
  for (Eigen::Index k = 0; k < r; ++k) {
    map_(k, independent_[static_cast<std::size_t>(k)]) = 1.0;
    for (Eigen::Index l = 0; l < beta_.cols(); ++l) map_(k, dependent_[static_cast<std::size_t>(l)]) = beta_(k, l);
  }
}

Eigen::MatrixXd BaseParameters::select(const Eigen::MatrixXd& y_full) const {
  Eigen::MatrixXd y(y_full.rows(), size());
  for (Eigen::Index k = 0; k < size(); ++k) y.col(k) = y_full.col(independent_[static_cast<std::size_t>(k)]);
  return y;
}

std::string BaseParameters::name(const ParameterLayout& layout, Eigen::Index k) const {
  const bool regrouped = (beta_.row(k).array() != 0.0).any();
  return layout.name(independent_[static_cast<std::size_t>(k)]) + (regrouped ? "+" : "");
}

std::string BaseParameters::regrouping(const ParameterLayout& layout) const {
  std::ostringstream os;
  char number[32];
  for (Eigen::Index k = 0; k < size(); ++k) {
    os << "b" << k + 1 << " = " << layout.name(independent_[static_cast<std::size_t>(k)]);
    for (Eigen::Index l = 0; l < beta_.cols(); ++l) {
      const double c = beta_(k, l);
      if (c == 0.0) continue;
      std::snprintf(number, sizeof number, "%.4g", std::abs(c));
      os << (c < 0.0 ? " - " : " + ") << number << " " << layout.name(dependent_[static_cast<std::size_t>(l)]);
    }
    os << "\n";
  }
  os << "not identifiable:";
  bool any = false;
  for (Eigen::Index l = 0; l < beta_.cols(); ++l) {
    if ((beta_.col(l).array() == 0.0).all()) {
      os << " " << layout.name(dependent_[static_cast<std::size_t>(l)]);
      any = true;
    }
  }
  if (!any) os << " none";
  os << "\n";
  return os.str();
}

BaseParameters find_base_parameters(ChainRegressor& regressor, const BaseParameterOptions& o) {
  const Eigen::Index n = regressor.dof();
  const Eigen::Index p = regressor.parameters();
  if (o.samples * n < p) throw std::invalid_argument("base parameters: fewer stacked rows than parameters");
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd y(o.samples * n, p);
  control::JointVector q(n), qd(n), qdd(n);
  for (int s = 0; s < o.samples; ++s) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double scale = regressor.model().type(i) == control::JointType::kPrismatic ? 0.1 : 1.0;
      q[i] = scale * o.position_range_rad * u(rng);
      qd[i] = scale * o.velocity_range_rad_s * u(rng);
      qdd[i] = scale * o.acceleration_range_rad_s2 * u(rng);
    }
    regressor.compute(q, qd, qdd, y.middleRows(s * n, n));
  }
  // Unit-norm columns (zero columns stay zero and are pivoted last).
  Eigen::VectorXd scale(p);
  for (Eigen::Index c = 0; c < p; ++c) {
    const double norm = y.col(c).norm();
    scale[c] = norm > 0.0 ? norm : 1.0;
    y.col(c) /= scale[c];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(y);
  const Eigen::MatrixXd r_full = qr.matrixR().topRows(p).triangularView<Eigen::Upper>();
  const double largest = std::abs(r_full(0, 0));
  Eigen::Index rank = 0;
  while (rank < p && std::abs(r_full(rank, rank)) > o.rank_tolerance * largest) ++rank;
  const auto& perm = qr.colsPermutation().indices();
  std::vector<Eigen::Index> independent, dependent;
  for (Eigen::Index k = 0; k < rank; ++k) independent.push_back(perm[k]);
  for (Eigen::Index k = rank; k < p; ++k) dependent.push_back(perm[k]);
  const Eigen::MatrixXd r1 = r_full.topLeftCorner(rank, rank);
  const Eigen::MatrixXd r2 = r_full.topRightCorner(rank, p - rank);
  Eigen::MatrixXd beta_scaled = r1.triangularView<Eigen::Upper>().solve(r2);
  // Round-off below the tolerance is not a regrouping; exact zeros keep the report readable.
  for (Eigen::Index k = 0; k < beta_scaled.size(); ++k) {
    if (std::abs(beta_scaled(k)) < 1e-9) beta_scaled(k) = 0.0;
  }
  // Y_D = Y_I β in the units of π: β = S_I⁻¹ β_s S_D.
  Eigen::MatrixXd beta(rank, p - rank);
  for (Eigen::Index k = 0; k < rank; ++k) {
    for (Eigen::Index l = 0; l < p - rank; ++l) {
      beta(k, l) = beta_scaled(k, l) * scale[dependent[static_cast<std::size_t>(l)]] / scale[independent[static_cast<std::size_t>(k)]];
    }
  }
  return BaseParameters(p, std::move(independent), std::move(dependent), std::move(beta));
}

}  // namespace motion::ident
