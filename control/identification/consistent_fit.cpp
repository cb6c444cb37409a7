#include "control/identification/consistent_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include "control/identification/physical_consistency.hpp"

namespace motion::ident {

namespace {

/// The parameters that must stay positive: each joint's Coulomb, viscous, Stribeck and armature term.
std::vector<Eigen::Index> positive_terms(const ParameterLayout& layout) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index j = 0; j < layout.dof(); ++j) {
    for (JointTerm t : {JointTerm::kCoulomb, JointTerm::kViscous, JointTerm::kStribeck, JointTerm::kArmature}) {
      if (const Eigen::Index k = layout.term(j, t); k >= 0) out.push_back(k);
    }
  }
  return out;
}

/// Relative scale of each parameter for the prior: its prior value, with floors by kind so a
/// zero prior (no friction given) still has a unit. An armature's floor is a link inertia's:
/// where the data see only a sum (a base joint's Izz + its armature) the prior splits it in
/// proportion to the scales, so a larger floor would hand the armature what belongs to the link.
Eigen::VectorXd prior_scale(const ParameterLayout& layout, const Eigen::VectorXd& prior) {
  Eigen::VectorXd s(prior.size());
  for (Eigen::Index k = 0; k < prior.size(); ++k) {
    double floor = 0.1;  // N m, N m s/rad for friction terms
    if (k < layout.dof() * kInertialPerLink) {
      const int kind = static_cast<int>(k % kInertialPerLink);
      floor = kind == 0 ? 0.1 : kind <= 3 ? 0.01 : 1e-3;  // kg, kg m, kg m²
    }
    s[k] = std::max(std::abs(prior[k]), floor);
  }
  for (Eigen::Index j = 0; j < layout.dof(); ++j) {
    if (const Eigen::Index k = layout.term(j, JointTerm::kArmature); k >= 0) s[k] = std::max(std::abs(prior[k]), 1e-3);
  }
  return s;
}

/// The logarithmic barrier of the consistent set, −Σ log det J_i(π) − Σ log π_k, with its
/// gradient and Hessian. J_i is linear in link i's ten parameters, J = Σ_j π_j E_j, so
/// ∂/∂π_j = −tr(J⁻¹E_j) and ∂²/∂π_j∂π_l = tr(J⁻¹E_j J⁻¹E_l).
class Barrier {
 public:
  Barrier(const ParameterLayout& layout) : links_(layout.dof()), positive_(positive_terms(layout)) {
    for (int j = 0; j < kInertialPerLink; ++j) {
      Eigen::VectorXd unit = Eigen::VectorXd::Zero(kInertialPerLink);
      unit[j] = 1.0;
      basis_[static_cast<std::size_t>(j)] = pseudo_inertia(unit, 0);
    }
  }

  /// The barrier at π; +∞ outside the strict interior.
  double value(const Eigen::VectorXd& pi) const {
    constexpr double kOutside = std::numeric_limits<double>::infinity();
    double v = 0.0;
    for (Eigen::Index i = 0; i < links_; ++i) {
      const Eigen::LLT<Eigen::Matrix4d> llt(pseudo_inertia(pi, i));
      if (llt.info() != Eigen::Success) return kOutside;
      const Eigen::Vector4d d = Eigen::Matrix4d(llt.matrixL()).diagonal();
      if (!(d.minCoeff() > 0.0)) return kOutside;
      v -= 2.0 * d.array().log().sum();
    }
    for (Eigen::Index k : positive_) {
      if (!(pi[k] > 0.0)) return kOutside;
      v -= std::log(pi[k]);
    }
    return v;
  }

  /// Adds the barrier's gradient and Hessian at an interior π.
  void add_derivatives(const Eigen::VectorXd& pi, Eigen::VectorXd& grad, Eigen::MatrixXd& hess) const {
    for (Eigen::Index i = 0; i < links_; ++i) {
      const Eigen::Matrix4d inv = pseudo_inertia(pi, i).inverse();
      std::array<Eigen::Matrix4d, kInertialPerLink> w;
      for (int j = 0; j < kInertialPerLink; ++j) w[static_cast<std::size_t>(j)] = inv * basis_[static_cast<std::size_t>(j)];
      const Eigen::Index at = i * kInertialPerLink;
      for (int j = 0; j < kInertialPerLink; ++j) {
        grad[at + j] -= w[static_cast<std::size_t>(j)].trace();
        for (int l = 0; l < kInertialPerLink; ++l) {
          hess(at + j, at + l) += (w[static_cast<std::size_t>(j)] * w[static_cast<std::size_t>(l)]).trace();
        }
      }
    }
    for (Eigen::Index k : positive_) {
      grad[k] -= 1.0 / pi[k];
      hess(k, k) += 1.0 / (pi[k] * pi[k]);
    }
  }

  /// How many barrier terms (the duality gap of a barrier minimiser is count()/t).
  double count() const { return 4.0 * static_cast<double>(links_) + static_cast<double>(positive_.size()); }
  const std::vector<Eigen::Index>& positive() const { return positive_; }

 private:
  Eigen::Index links_;
  std::vector<Eigen::Index> positive_;
  std::array<Eigen::Matrix4d, kInertialPerLink> basis_{};
};

}  // namespace

ConsistentParameters consistent_parameters(const ParameterLayout& layout, const BaseParameters& base,
                                           const Eigen::VectorXd& base_estimate, const Eigen::MatrixXd& information,
                                           const Eigen::VectorXd& prior, const ConsistentFitOptions& o) {
  const Eigen::Index p = layout.size();
  const Eigen::Index r = base.size();
  if (prior.size() != p || base.full_size() != p || base_estimate.size() != r || information.rows() != r) {
    throw std::invalid_argument("consistent fit: sizes of layout, base parameters and estimate differ");
  }
  for (Eigen::Index i = 0; i < layout.dof(); ++i) {
    if (Eigen::LLT<Eigen::Matrix4d>(pseudo_inertia(prior, i)).info() != Eigen::Success) {
      throw std::invalid_argument("consistent fit: the prior's link " + std::to_string(i + 1) +
                                  " is not physically consistent");
    }
  }
  // The convex problem  min f(π) = (Kπ − π̂_b)ᵀ H (Kπ − π̂_b) + λ ‖S⁻¹(π − prior)‖²  over the
  // consistent set, by the barrier method: minimise t·f + barrier by damped Newton steps for
  // t growing twentyfold until the duality gap count/t is below the tolerance.
  const Eigen::MatrixXd h = 0.5 * (information + information.transpose());
  const Eigen::MatrixXd& k_map = base.map();
  const Eigen::VectorXd s2inv = prior_scale(layout, prior).array().square().inverse().matrix();
  const double lambda = o.prior_weight;
  const Eigen::MatrixXd hess_f = 2.0 * (k_map.transpose() * h * k_map) + 2.0 * lambda * Eigen::MatrixXd(s2inv.asDiagonal());
  const auto f_of = [&](const Eigen::VectorXd& pi) {
    const Eigen::VectorXd e = k_map * pi - base_estimate;
    return e.dot(h * e) + lambda * (pi - prior).cwiseAbs2().dot(s2inv);
  };
  const auto grad_f = [&](const Eigen::VectorXd& pi) -> Eigen::VectorXd {
    return 2.0 * (k_map.transpose() * (h * (k_map * pi - base_estimate))) + 2.0 * lambda * (pi - prior).cwiseProduct(s2inv);
  };

  // A Newton system, Jacobi-scaled, with two refinement steps.
  const auto scaled_solve = [](const Eigen::MatrixXd& m, const Eigen::VectorXd& rhs) -> Eigen::VectorXd {
    const Eigen::VectorXd d = m.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(d.asDiagonal() * m * d.asDiagonal());
    Eigen::VectorXd x = d.cwiseProduct(ldlt.solve(d.cwiseProduct(rhs)));
    for (int k = 0; k < 2; ++k) x += d.cwiseProduct(ldlt.solve(d.cwiseProduct(rhs - m * x)));
    return x;
  };
  const Barrier barrier(layout);
  // Without the constraints the minimum is one linear least-squares solve; when it is
  // consistent it is the answer (so a consistent estimate is left where it is).
  {
    // As least squares, [A K; √λ S⁻¹] δ = [A (π̂_b − K prior); 0] with AᵀA = H, by QR: the
    // normal equations would square a condition number that is already large.
    const Eigen::MatrixXd a =
        Eigen::LLT<Eigen::MatrixXd>(h + 1e-14 * h.diagonal().maxCoeff() * Eigen::MatrixXd::Identity(r, r)).matrixU();
    Eigen::MatrixXd stacked(r + p, p);
    stacked.topRows(r) = a * k_map;
    stacked.bottomRows(p) = std::sqrt(lambda) * Eigen::MatrixXd(s2inv.cwiseSqrt().asDiagonal());
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(r + p);
    rhs.head(r) = a * (base_estimate - k_map * prior);
    const Eigen::VectorXd free = prior + stacked.colPivHouseholderQr().solve(rhs);
    if (free.allFinite() && physically_consistent(layout, free)) {
      ConsistentParameters out;
      out.pi = free;
      out.base = k_map * free;
      const Eigen::VectorXd e = out.base - base_estimate;
      out.mahalanobis = std::sqrt(std::max(e.dot(h * e), 0.0));
      return out;
    }
  }
  Eigen::VectorXd pi = prior;
  const Eigen::VectorXd scale = prior_scale(layout, prior);
  for (Eigen::Index k : barrier.positive()) pi[k] = std::max(pi[k], 1e-3 * scale[k]);  // strictly inside

  // The first t balances the two parts' gradients; the gap tolerance is absolute in f's units
  // (squared standard deviations), far below what a fit can tell.
  Eigen::VectorXd gb = Eigen::VectorXd::Zero(p);
  Eigen::MatrixXd hb = Eigen::MatrixXd::Zero(p, p);
  barrier.add_derivatives(pi, gb, hb);
  double t = std::clamp(gb.norm() / std::max(grad_f(pi).norm(), 1e-300), 1e-12, 1e12);
  const double gap = o.tolerance;
  int newton_steps = 0;
  for (int outer = 0; outer < 200 && newton_steps < o.max_iterations; ++outer) {
    for (int inner = 0; inner < 100 && newton_steps < o.max_iterations; ++inner, ++newton_steps) {
      Eigen::VectorXd g = t * grad_f(pi);
      Eigen::MatrixXd hs = t * hess_f;
      barrier.add_derivatives(pi, g, hs);
      // (Scaled: the data's curvature and the prior's differ by many orders of magnitude.)
      const Eigen::VectorXd step = scaled_solve(hs, -g);
      const double decrement = -g.dot(step);  // Newton decrement squared
      if (!std::isfinite(decrement) || decrement < 1e-12) break;
      const double phi = t * f_of(pi) + barrier.value(pi);
      double alpha = 1.0;
      Eigen::VectorXd trial = pi + step;
      double trial_phi = t * f_of(trial) + barrier.value(trial);
      while (!(trial_phi <= phi - 0.25 * alpha * decrement) && alpha > 1e-12) {
        alpha *= 0.5;
        trial = pi + alpha * step;
        trial_phi = t * f_of(trial) + barrier.value(trial);
      }
      if (!(trial_phi < phi)) break;  // no progress at round-off
      pi = trial;
    }
    if (barrier.count() / t < gap) break;
    t *= 20.0;
  }

  ConsistentParameters out;
  out.pi = pi;
  out.base = k_map * pi;
  const Eigen::VectorXd e = out.base - base_estimate;
  out.mahalanobis = std::sqrt(std::max(e.dot(h * e), 0.0));
  out.iterations = newton_steps;
  return out;
}

}  // namespace motion::ident
