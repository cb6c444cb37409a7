#include "tools/motion-ident/tracking_gains.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "control/models/chain_dynamics.hpp"

namespace motion::ident_tool {

namespace {

/// S(d) = |d|² I − d dᵀ: the parallel-axis term of a unit mass at d.
control::Mat3 parallel_axis(const control::Vec3& d) {
  return d.squaredNorm() * control::Mat3::Identity() - d * d.transpose();
}

/// Calls `take(q)` on the run's states: 400 of one period of `e` (its start, q(0), first) and
/// as many on the straight path from `rest` to that start.
template <typename Take>
void for_each_run_state(const ident::FourierExcitation& e, const control::JointVector& rest, Take&& take) {
  control::JointVector q, qd, qdd, start;
  e.sample(0.0, start, qd, qdd);
  constexpr int kSamples = 400;
  for (int k = 0; k < kSamples; ++k) {
    e.sample(e.period_s * k / kSamples, q, qd, qdd);
    take(q);
    take(rest + (start - rest) * (static_cast<double>(k) / kSamples));
  }
}

}  // namespace

control::ChainModel with_payload(const control::ChainModel& model, const PayloadBound& p) {
  std::vector<control::ChainJointSpec> specs;
  for (Eigen::Index i = 0; i < model.dof(); ++i) specs.push_back(model.spec(i));
  control::LinkInertia& link = specs.back().link;
  const double m = link.mass_kg + p.mass_kg;
  const control::Vec3 at = p.offset_m * model.axis(model.dof() - 1);
  const control::Vec3 com = (link.mass_kg * link.com_m + p.mass_kg * at) / m;
  const control::Mat3 payload_inertia = 0.4 * p.mass_kg * p.radius_m * p.radius_m * control::Mat3::Identity();
  link.inertia_kgm2 = link.inertia_kgm2 + link.mass_kg * parallel_axis(link.com_m - com) + payload_inertia +
                      p.mass_kg * parallel_axis(at - com);
  link.mass_kg = m;
  link.com_m = com;
  return control::ChainModel(model.name() + "+payload", specs, model.gravity());
}

PayloadBound lightest(const PayloadBound& bound) {
  if (!(bound.min_mass_kg >= 0.0) || bound.min_mass_kg > bound.mass_kg) {
    throw std::invalid_argument("payload: the least mass must lie between 0 and the bound");
  }
  PayloadBound p = bound;
  p.mass_kg = bound.min_mass_kg;
  return p;
}

InertiaRange inertia_range(const control::ChainModel& model, const ident::FourierExcitation& e, const control::JointVector& rest,
                           const PayloadBound& payload) {
  if (!(payload.mass_kg >= 0.0) || !(payload.radius_m >= 0.0)) throw std::invalid_argument("payload bound: mass and radius ≥ 0");
  const control::ChainModel loaded = with_payload(model, payload);
  control::ChainDynamics dynamics(loaded);
  const Eigen::Index n = model.dof();
  InertiaRange range{control::JointVector::Constant(n, std::numeric_limits<double>::infinity()), control::JointVector::Zero(n)};
  control::JointMatrix m;
  const auto take = [&](const control::JointVector& at) {
    dynamics.mass_matrix(at, m);
    for (Eigen::Index j = 0; j < n; ++j) {
      range.low[j] = std::min(range.low[j], m(j, j));
      range.high[j] = std::max(range.high[j], m(j, j));
    }
  };
  for_each_run_state(e, rest, take);
  return range;
}

control::JointVector unmodelled_torque_bound(const control::ChainModel& model, const ident::FourierExcitation& e,
                                             const control::JointVector& rest, const PayloadBound& payload, double friction_fraction) {
  const control::ChainModel loaded = with_payload(model, payload);
  control::ChainDynamics with(loaded), without(model);
  const Eigen::Index n = model.dof();
  control::JointVector bound = control::JointVector::Zero(n), g1, g0;
  const auto take = [&](const control::JointVector& at) {
    with.gravity(at, g1);
    without.gravity(at, g0);
    bound = bound.cwiseMax((g1 - g0).cwiseAbs());
  };
  for_each_run_state(e, rest, take);
  for (Eigen::Index j = 0; j < n; ++j) bound[j] += friction_fraction * model.spec(j).effort_limit;
  return bound;
}

double inertia_ratio_bound(const control::ChainModel& law_model, const control::ChainModel& lightest,
                           const ident::FourierExcitation& e, const control::JointVector& rest) {
  control::ChainDynamics hat(law_model), low(lightest);
  const Eigen::Index n = law_model.dof();
  control::JointMatrix mh, ml;
  double ratio = 0.0;
  const auto take = [&](const control::JointVector& at) {
    hat.mass_matrix(at, mh);
    low.mass_matrix(at, ml);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(mh.topLeftCorner(n, n)),
                                                                        Eigen::MatrixXd(ml.topLeftCorner(n, n)), Eigen::EigenvaluesOnly);
    ratio = std::max(ratio, eig.eigenvalues().maxCoeff());
  };
  for_each_run_state(e, rest, take);
  return ratio;
}

double delay_limited_natural_frequency(double s, double delay_s, double phase_rad) noexcept {
  return phase_rad / (3.0 * s * delay_s);
}

double step_error_peak_rad(double d, double j, double wn) noexcept { return 2.0 * std::exp(-2.0) * d / (j * wn * wn); }

}  // namespace motion::ident_tool
