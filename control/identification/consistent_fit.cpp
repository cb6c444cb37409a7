#include "control/identification/consistent_fit.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "control/identification/physical_consistency.hpp"

namespace motion::ident {

namespace {

/// Which of the log-Cholesky factor's entries each θ of a link is, row-major in the lower triangle.
constexpr int kRow[kInertialPerLink] = {0, 1, 1, 2, 2, 2, 3, 3, 3, 3};
constexpr int kCol[kInertialPerLink] = {0, 0, 1, 0, 1, 2, 0, 1, 2, 3};

bool squared_term(const ParameterLayout& layout, Eigen::Index k) {
  for (Eigen::Index j = 0; j < layout.dof(); ++j) {
    for (JointTerm t : {JointTerm::kCoulomb, JointTerm::kViscous, JointTerm::kStribeck, JointTerm::kArmature}) {
      if (layout.term(j, t) == k) return true;
    }
  }
  return false;
}

class Parameterisation {
 public:
  explicit Parameterisation(const ParameterLayout& layout) : links_(layout.dof()) {
    squared_.resize(static_cast<std::size_t>(layout.size()));
    for (Eigen::Index k = links_ * kInertialPerLink; k < layout.size(); ++k) squared_[static_cast<std::size_t>(k)] = squared_term(layout, k);
  }

  Eigen::VectorXd theta_of(const Eigen::VectorXd& pi) const {
    Eigen::VectorXd theta(pi.size());
    for (Eigen::Index i = 0; i < links_; ++i) {
      const Eigen::LLT<Eigen::Matrix4d> llt(pseudo_inertia(pi, i));
      if (llt.info() != Eigen::Success) throw std::invalid_argument("consistent fit: the prior's link " + std::to_string(i + 1) + " is not physically consistent");
      const Eigen::Matrix4d l = llt.matrixL();
      for (int k = 0; k < kInertialPerLink; ++k) {
        const double v = l(kRow[k], kCol[k]);
        theta[i * kInertialPerLink + k] = kRow[k] == kCol[k] ? std::log(v) : v;
      }
    }
    for (Eigen::Index k = links_ * kInertialPerLink; k < pi.size(); ++k) {
      // A square root of zero has no gradient: start a hair above it.
      theta[k] = squared_[static_cast<std::size_t>(k)] ? std::sqrt(std::max(pi[k], 1e-8)) : pi[k];
    }
    return theta;
  }

  /// π(θ) and dπ/dθ.
  void evaluate(const Eigen::VectorXd& theta, Eigen::VectorXd& pi, Eigen::MatrixXd& jac) const {
    const Eigen::Index p = theta.size();
    pi.resize(p);
    jac = Eigen::MatrixXd::Zero(p, p);
    for (Eigen::Index i = 0; i < links_; ++i) {
      Eigen::Matrix4d l = Eigen::Matrix4d::Zero();
      for (int k = 0; k < kInertialPerLink; ++k) {
        const double t = theta[i * kInertialPerLink + k];
        l(kRow[k], kCol[k]) = kRow[k] == kCol[k] ? std::exp(t) : t;
      }
      const Eigen::Index at = i * kInertialPerLink;
      pi.segment<kInertialPerLink>(at) = link_parameters(l * l.transpose());
      for (int k = 0; k < kInertialPerLink; ++k) {
        Eigen::Matrix4d dl = Eigen::Matrix4d::Zero();
        dl(kRow[k], kCol[k]) = kRow[k] == kCol[k] ? l(kRow[k], kCol[k]) : 1.0;
        // J = L Lᵀ ⇒ dJ = dL Lᵀ + L dLᵀ, and the map from J to the ten parameters is linear.
        jac.block<kInertialPerLink, 1>(at, at + k) = link_parameters(dl * l.transpose() + l * dl.transpose());
      }
    }
    for (Eigen::Index k = links_ * kInertialPerLink; k < p; ++k) {
      const bool sq = squared_[static_cast<std::size_t>(k)];
      pi[k] = sq ? theta[k] * theta[k] : theta[k];
      jac(k, k) = sq ? 2.0 * theta[k] : 1.0;
    }
  }

 private:
  Eigen::Index links_;
  std::vector<bool> squared_;
};

/// Relative scale of each parameter for the prior: its prior value, with floors by kind so a
/// zero prior (no friction given) still has a unit.
Eigen::VectorXd prior_scale(const ParameterLayout& layout, const Eigen::VectorXd& prior) {
  Eigen::VectorXd s(prior.size());
  for (Eigen::Index k = 0; k < prior.size(); ++k) {
    double floor = 0.1;  // N m, N m s/rad, kg m² for joint terms
    if (k < layout.dof() * kInertialPerLink) {
      const int kind = static_cast<int>(k % kInertialPerLink);
      floor = kind == 0 ? 0.1 : kind <= 3 ? 0.01 : 1e-3;  // kg, kg m, kg m²
    }
    s[k] = std::max(std::abs(prior[k]), floor);
  }
  return s;
}

}  // namespace

ConsistentParameters consistent_parameters(const ParameterLayout& layout, const BaseParameters& base,
                                           const Eigen::VectorXd& base_estimate, const Eigen::MatrixXd& information,
                                           const Eigen::VectorXd& prior, const ConsistentFitOptions& o) {
  const Eigen::Index p = layout.size();
  const Eigen::Index r = base.size();
  if (prior.size() != p || base.full_size() != p || base_estimate.size() != r || information.rows() != r) {
    throw std::invalid_argument("consistent fit: sizes of layout, base parameters and estimate differ");
  }
  // H = AᵀA; a tiny ridge keeps the factor defined when H is only semi-definite by round-off.
  const Eigen::MatrixXd h = 0.5 * (information + information.transpose());
  const Eigen::MatrixXd a =
      Eigen::LLT<Eigen::MatrixXd>(h + 1e-14 * h.diagonal().maxCoeff() * Eigen::MatrixXd::Identity(r, r)).matrixU();
  const Eigen::VectorXd scale = prior_scale(layout, prior);
  const double w = std::sqrt(o.prior_weight);

  const Parameterisation param(layout);
  // Start from the prior, but with each joint term the data give directly taken from the estimate.
  Eigen::VectorXd start = prior;
  for (Eigen::Index k = 0; k < r; ++k) {
    const Eigen::Index full = base.independent()[static_cast<std::size_t>(k)];
    if (full >= layout.dof() * kInertialPerLink && (base.beta().row(k).array() == 0.0).all()) start[full] = base_estimate[k];
  }
  Eigen::VectorXd theta = param.theta_of(start);

  const Eigen::MatrixXd ak = a * base.map();
  Eigen::VectorXd pi;
  Eigen::MatrixXd dpi;
  const auto residual = [&](const Eigen::VectorXd& t, Eigen::VectorXd& res, Eigen::MatrixXd* jac) {
    param.evaluate(t, pi, dpi);
    res.resize(r + p);
    res.head(r) = a * (base.map() * pi - base_estimate);
    res.tail(p) = w * (pi - prior).cwiseQuotient(scale);
    if (jac != nullptr) {
      jac->resize(r + p, p);
      jac->topRows(r) = ak * dpi;
      jac->bottomRows(p) = w * scale.cwiseInverse().asDiagonal() * dpi;
    }
  };

  Eigen::VectorXd res, trial_res;
  Eigen::MatrixXd jac;
  residual(theta, res, &jac);
  double cost = res.squaredNorm();
  double mu = 1e-3;
  int it = 0;
  bool converged = false;
  for (; it < o.max_iterations && cost > 0.0 && !converged; ++it) {
    const Eigen::VectorXd damping = jac.colwise().norm().transpose().cwiseMax(1e-12);
    bool accepted = false;
    for (int tries = 0; tries < 30 && !accepted; ++tries) {
      Eigen::MatrixXd aug(r + 2 * p, p);
      aug.topRows(r + p) = jac;
      aug.bottomRows(p) = std::sqrt(mu) * damping.asDiagonal();
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(r + 2 * p);
      rhs.head(r + p) = -res;
      const Eigen::VectorXd step = aug.colPivHouseholderQr().solve(rhs);
      const Eigen::VectorXd trial = theta + step;
      residual(trial, trial_res, nullptr);
      const double trial_cost = trial_res.squaredNorm();
      if (std::isfinite(trial_cost) && trial_cost < cost) {
        const double gain = cost - trial_cost;
        theta = trial;
        accepted = true;
        mu = std::max(mu / 3.0, 1e-12);
        residual(theta, res, &jac);
        cost = trial_cost;
        converged = gain < 1e-15 * cost;
      } else {
        mu *= 4.0;
      }
    }
    if (!accepted) break;  // no step lowers the cost: at the minimum to round-off
  }
  residual(theta, res, nullptr);
  ConsistentParameters out;
  out.pi = pi;
  out.base = base.map() * pi;
  out.mahalanobis = res.head(r).norm();
  out.iterations = it;
  return out;
}

}  // namespace motion::ident
