#include "control/models/independent_axes.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace motion::control {

IndependentAxes::IndependentAxes(const std::vector<double>& inertia_kgm2)
    : n_(static_cast<Eigen::Index>(inertia_kgm2.size())) {
  if (inertia_kgm2.empty() || inertia_kgm2.size() > static_cast<std::size_t>(kMaxJoints)) {
    throw std::invalid_argument("independent axes: 1.." + std::to_string(kMaxJoints) + " axes, got " +
                                std::to_string(inertia_kgm2.size()));
  }
  inertia_.resize(n_);
  for (Eigen::Index i = 0; i < n_; ++i) {
    const double j = inertia_kgm2[static_cast<std::size_t>(i)];
    if (!std::isfinite(j) || j <= 0.0) {
      throw std::invalid_argument("independent axes: inertia of axis " + std::to_string(i) + " must be finite and > 0");
    }
    inertia_[i] = j;
  }
  m_work_.setZero(n_, n_);
  c_work_.setZero(n_, n_);
  g_work_.setZero(n_);
}

void IndependentAxes::mass_matrix(const JointVector&, JointMatrix& m) noexcept {
  m.setZero(n_, n_);
  m.diagonal() = inertia_;
}

void IndependentAxes::coriolis_matrix(const JointVector&, const JointVector&, JointMatrix& c) noexcept {
  c.setZero(n_, n_);
}

void IndependentAxes::gravity(const JointVector&, JointVector& g) noexcept { g.setZero(n_); }

void IndependentAxes::inverse_dynamics(const JointVector&, const JointVector&, const JointVector& qdd,
                                       JointVector& tau) noexcept {
  tau = inertia_.cwiseProduct(qdd);
}

double IndependentAxes::energy(const JointVector&, const JointVector& qd) noexcept {
  return 0.5 * inertia_.dot(qd.cwiseProduct(qd));
}

}  // namespace motion::control
