#include "control/identification/excitation_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace motion::ident {

double excitation_condition(ChainRegressor& regressor, const BaseParameters& base, const FourierExcitation& e,
                            int samples) {
  const Eigen::Index n = regressor.dof();
  Eigen::MatrixXd y_full(n, regressor.parameters());
  Eigen::MatrixXd y(samples * n, base.size());
  control::JointVector q, qd, qdd;
  for (int s = 0; s < samples; ++s) {
    e.sample(e.period_s * s / samples, q, qd, qdd);
    regressor.compute(q, qd, qdd, y_full);
    y.middleRows(s * n, n) = base.select(y_full);
  }
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    const double norm = y.col(c).norm();
    if (norm <= 0.0) return std::numeric_limits<double>::infinity();
    y.col(c) /= norm;
  }
  const Eigen::MatrixXd gram = y.transpose() * y;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram, Eigen::EigenvaluesOnly);
  const double low = eig.eigenvalues().minCoeff(), high = eig.eigenvalues().maxCoeff();
  return low > 1e-14 * high ? std::sqrt(high / low) : std::numeric_limits<double>::infinity();
}

bool fit_to_limits(FourierExcitation& e, const ExcitationLimits& limits, double margin, int samples) {
  const Eigen::Index n = e.dof();
  FourierExcitation shape = e;
  shape.offset_rad.setZero(n);
  control::JointVector lo = control::JointVector::Constant(n, std::numeric_limits<double>::infinity());
  control::JointVector hi = -lo, vmax = control::JointVector::Zero(n), amax = control::JointVector::Zero(n);
  control::JointVector q, qd, qdd;
  for (int s = 0; s < samples; ++s) {
    shape.sample(e.period_s * s / samples, q, qd, qdd);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    vmax = vmax.cwiseMax(qd.cwiseAbs());
    amax = amax.cwiseMax(qdd.cwiseAbs());
  }
  bool moving = true;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double span = hi[j] - lo[j];
    if (!(span > 0.0) || !(vmax[j] > 0.0) || !(amax[j] > 0.0)) {
      moving = false;
      continue;
    }
    const double range = limits.position_max_rad[j] - limits.position_min_rad[j];
    const double scale = margin * std::min({range / span, limits.velocity_rad_s[j] / vmax[j], limits.acceleration_rad_s2[j] / amax[j]});
    e.a.row(j) *= scale;
    e.b.row(j) *= scale;
    const double centre = 0.5 * (limits.position_max_rad[j] + limits.position_min_rad[j]);
    e.offset_rad[j] = centre - 0.5 * scale * (hi[j] + lo[j]);
  }
  return moving;
}

namespace {

/// The free coefficients (all harmonics but the last, which brings the start to rest), each
/// joint's normalised to unit length: the scale is fit_to_limits' to choose.
struct Candidate {
  Eigen::MatrixXd a, b;
  void normalise() {
    for (Eigen::Index j = 0; j < a.rows(); ++j) {
      const double norm = std::sqrt(a.row(j).squaredNorm() + b.row(j).squaredNorm());
      if (norm > 0.0) {
        a.row(j) /= norm;
        b.row(j) /= norm;
      }
    }
  }
};

}  // namespace

ExcitationDesign design_excitation(ChainRegressor& regressor, const BaseParameters& base, const ExcitationLimits& limits,
                                   const ExcitationOptions& o) {
  const Eigen::Index n = regressor.dof();
  if (o.harmonics < 2) throw std::invalid_argument("excitation: at least 2 harmonics (one brings the start to rest)");
  if (o.period_s <= 0.0 || o.margin <= 0.0 || o.margin > 1.0) throw std::invalid_argument("excitation: period > 0, margin in (0, 1]");
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!(limits.position_max_rad[j] > limits.position_min_rad[j]) || !(limits.velocity_rad_s[j] > 0.0) ||
        !(limits.acceleration_rad_s2[j] > 0.0)) {
      throw std::invalid_argument("excitation: joint " + std::to_string(j + 1) +
                                  " needs a position range and positive velocity and acceleration limits");
    }
  }
  const int free = o.harmonics - 1;
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> g(0.0, 1.0);
  int evaluations = 0;
  const auto realise = [&](const Candidate& c) {
    FourierExcitation e;
    e.period_s = o.period_s;
    e.a = Eigen::MatrixXd::Zero(n, o.harmonics);
    e.b = Eigen::MatrixXd::Zero(n, o.harmonics);
    e.a.leftCols(free) = c.a;
    e.b.leftCols(free) = c.b;
    e.offset_rad.setZero(n);
    e.make_rest_at_start();
    return e;
  };
  const auto cost = [&](const Candidate& c, FourierExcitation& e) {
    ++evaluations;
    e = realise(c);
    if (!fit_to_limits(e, limits, o.margin, o.check_samples)) return std::numeric_limits<double>::infinity();
    return std::log(excitation_condition(regressor, base, e, o.condition_samples));
  };
  const auto random_candidate = [&] {
    Candidate c{Eigen::MatrixXd(n, free), Eigen::MatrixXd(n, free)};
    for (Eigen::Index k = 0; k < c.a.size(); ++k) {
      c.a(k) = g(rng);
      c.b(k) = g(rng);
    }
    c.normalise();
    return c;
  };

  Candidate best = random_candidate();
  FourierExcitation best_e;
  double best_cost = cost(best, best_e);
  for (int k = 1; k < o.initial_candidates; ++k) {
    Candidate c = random_candidate();
    FourierExcitation e;
    const double f = cost(c, e);
    if (f < best_cost) {
      best = c;
      best_e = e;
      best_cost = f;
    }
  }
  double sigma = 0.3;
  while (evaluations < o.iterations) {
    Candidate c = best;
    for (Eigen::Index k = 0; k < c.a.size(); ++k) {
      c.a(k) += sigma * g(rng);
      c.b(k) += sigma * g(rng);
    }
    c.normalise();
    FourierExcitation e;
    const double f = cost(c, e);
    if (f < best_cost) {
      best = c;
      best_e = e;
      best_cost = f;
      sigma *= std::exp(1.0 / 3.0);
    } else {
      sigma *= std::exp(-1.0 / 12.0);  // with the success factor, steady at a 1/5 success rate
    }
    sigma = std::clamp(sigma, 1e-3, 1.0);
  }
  if (!std::isfinite(best_cost)) throw std::runtime_error("excitation: no candidate makes every base parameter identifiable");
  return ExcitationDesign{best_e, std::exp(best_cost), evaluations};
}

}  // namespace motion::ident
