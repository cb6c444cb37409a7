#include "control/identification/least_squares_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "control/identification/identification_error.hpp"

namespace motion::ident {

Eigen::MatrixXd stacked_base_regressor(ChainRegressor& regressor, const BaseParameters& base,
                                       const IdentificationSamples& s, bool reference) {
  const Eigen::Index n = regressor.dof();
  Eigen::MatrixXd y_full(n, regressor.parameters());
  Eigen::MatrixXd y(s.rows() * n, base.size());
  const Eigen::MatrixXd& sq = reference ? s.q_ref : s.q;
  const Eigen::MatrixXd& sqd = reference ? s.qd_ref : s.qd;
  const Eigen::MatrixXd& sqdd = reference ? s.qdd_ref : s.qdd;
  for (Eigen::Index k = 0; k < s.rows(); ++k) {
    const control::JointVector q = sq.row(k).transpose(), qd = sqd.row(k).transpose(), qdd = sqdd.row(k).transpose();
    regressor.compute(q, qd, qdd, y_full);
    y.middleRows(k * n, n) = base.select(y_full);
  }
  return y;
}

double scaled_condition_number(const Eigen::MatrixXd& y) {
  Eigen::MatrixXd scaled = y;
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    const double norm = y.col(c).norm();
    if (!(norm > 0.0)) return std::numeric_limits<double>::infinity();
    scaled.col(c) /= norm;
  }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(scaled);
  const auto& sv = svd.singularValues();
  return sv[sv.size() - 1] > 0.0 ? sv[0] / sv[sv.size() - 1] : std::numeric_limits<double>::infinity();
}

BaseEstimate fit_base_parameters(ChainRegressor& regressor, const BaseParameters& base,
                                 const IdentificationSamples& s, const FitOptions& o) {
  const Eigen::Index n = regressor.dof();
  const Eigen::Index r = base.size();
  const Eigen::Index equations = s.rows() * n;
  char text[256];
  if (s.rows() == 0 || equations < static_cast<Eigen::Index>(o.min_rows_per_parameter) * r) {
    const double cond = s.rows() == 0 ? std::numeric_limits<double>::infinity()
                                      : scaled_condition_number(stacked_base_regressor(regressor, base, s));
    std::snprintf(text, sizeof text,
                  "recording too short: %lld equations for %lld base parameters (at least %d each); regressor condition number %.4g",
                  static_cast<long long>(equations), static_cast<long long>(r), o.min_rows_per_parameter, cond);
    throw IdentificationError(text);
  }
  const Eigen::MatrixXd y_all = stacked_base_regressor(regressor, base, s);
  const bool iv = o.instruments && s.q_ref.rows() == s.rows();
  const Eigen::MatrixXd z_all = iv ? stacked_base_regressor(regressor, base, s, true) : Eigen::MatrixXd();
  // Keep the equations of joints that move (see FitOptions::min_speed_rad_s): by the measured
  // speed, which is where the arm's friction turned (the reference's may not be, while the arm
  // lags it).
  std::vector<Eigen::Index> keep;
  std::vector<Eigen::Index> joint_of;
  for (Eigen::Index k = 0; k < s.rows(); ++k) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (std::abs(s.qd(k, j)) >= o.min_speed_rad_s) {
        keep.push_back(k * n + j);
        joint_of.push_back(j);
      }
    }
  }
  const auto m = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd y(m, r), z(iv ? m : 0, r);
  Eigen::VectorXd tau(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index row = keep[static_cast<std::size_t>(i)];
    y.row(i) = y_all.row(row);
    if (iv) z.row(i) = z_all.row(row);
    tau[i] = s.tau(row / n, row % n);
  }
  const double cond = scaled_condition_number(y);
  if (!(cond <= o.max_condition)) {
    std::snprintf(text, sizeof text,
                  "recording too poorly excited: regressor condition number %.4g exceeds %.4g (every base parameter must be excited)",
                  cond, o.max_condition);
    throw IdentificationError(text);
  }

  if (iv) {
    const double z_cond = scaled_condition_number(z);
    if (!(z_cond <= o.max_condition)) {
      std::snprintf(text, sizeof text,
                    "the reference too poorly excited for instruments: its regressor's condition number %.4g exceeds %.4g", z_cond,
                    o.max_condition);
      throw IdentificationError(text);
    }
  }
  // (Zᵀ Y)⁻¹ Zᵀ τ, with Z = Y for least squares; the square system is solved by a pivoted QR.
  const auto solve = [&](const Eigen::MatrixXd& yy, const Eigen::MatrixXd& zz, const Eigen::VectorXd& tt) -> Eigen::VectorXd {
    if (!iv) return yy.colPivHouseholderQr().solve(tt);
    return (zz.transpose() * yy).colPivHouseholderQr().solve(zz.transpose() * tt);
  };
  // Pass 1: ordinary least squares (or IV) for each joint's residual level.
  const Eigen::VectorXd ols = solve(y, z, tau);
  const Eigen::VectorXd residual = tau - y * ols;
  control::JointVector sigma(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    double ss = 0.0, level = 0.0, count = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (joint_of[static_cast<std::size_t>(i)] != j) continue;
      ss += residual[i] * residual[i];
      level += tau[i] * tau[i];
      count += 1.0;
    }
    const double dof_share = count - static_cast<double>(r) / static_cast<double>(n);
    // Noise-free data leave only round-off; a floor keeps the weights finite.
    sigma[j] = std::max(std::sqrt(ss / std::max(dof_share, 1.0)), 1e-9 * std::sqrt(level / std::max(count, 1.0)) + 1e-12);
  }
  // Pass 2: rows scaled by 1/σ_j.
  Eigen::MatrixXd yw = y, zw = z;
  Eigen::VectorXd tw = tau;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double w = sigma[joint_of[static_cast<std::size_t>(i)]];
    yw.row(i) /= w;
    if (iv) zw.row(i) /= w;
    tw[i] /= w;
  }
  BaseEstimate e;
  e.base = solve(yw, zw, tw);
  const double chi2 = (tw - yw * e.base).squaredNorm() / static_cast<double>(std::max<Eigen::Index>(m - r, 1));
  if (iv) {
    const Eigen::MatrixXd zy_inv = (zw.transpose() * yw).inverse();
    e.covariance = chi2 * zy_inv * (zw.transpose() * zw) * zy_inv.transpose();
    e.information = e.covariance.inverse();
  } else {
    e.information = yw.transpose() * yw / chi2;
    e.covariance = e.information.inverse();
  }
  e.sigma_nm = sigma * std::sqrt(chi2);
  e.condition_number = cond;
  e.equations = m;
  return e;
}

}  // namespace motion::ident
