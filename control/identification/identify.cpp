#include "control/identification/identify.hpp"

#include <chrono>

#include "control/identification/identification_error.hpp"
#include "control/identification/physical_parameters.hpp"

namespace motion::ident {

bool stribeck_excited(const IdentificationSamples& s, Eigen::Index joint, double vs, double min_fraction) {
  if (s.rows() == 0) return false;
  const auto slow = (s.qd.col(joint).array().abs() < 2.0 * vs).count();
  return static_cast<double>(slow) >= min_fraction * static_cast<double>(s.rows());
}

Identification identify(const control::ChainModel& nominal, const Recording& recording, const IdentifyOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index n = nominal.dof();
  if (static_cast<Eigen::Index>(recording.joints.size()) != n) {
    throw IdentificationError("the recording has " + std::to_string(recording.joints.size()) + " joints, the robot " +
                              std::to_string(n));
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (recording.joints[static_cast<std::size_t>(j)] != nominal.spec(j).name) {
      throw IdentificationError("the recording's joint " + std::to_string(j + 1) + " is '" +
                                recording.joints[static_cast<std::size_t>(j)] + "', the robot's '" + nominal.spec(j).name + "'");
    }
  }
  Identification id;
  id.samples = prepare_samples(recording, o.samples, id.sample_report);

  std::array<JointTerms, kMaxJoints> terms{};
  for (Eigen::Index j = 0; j < n; ++j) {
    terms[j] = o.terms;
    terms[j].stribeck = o.terms.stribeck &&
                        stribeck_excited(id.samples, j, o.terms.stribeck_velocity_rad_s, o.stribeck_min_fraction);
  }
  id.layout = ParameterLayout(n, terms);
  ChainRegressor regressor(nominal, id.layout);
  id.base = find_base_parameters(regressor, o.base);
  id.estimate = fit_base_parameters(regressor, id.base, id.samples, o.fit);

  const Eigen::VectorXd prior = parameters_of(nominal, id.layout);
  id.consistent = consistent_parameters(id.layout, id.base, id.estimate.base, id.estimate.information, prior, o.consistent);
  id.model = model_with(nominal, id.layout, id.consistent.pi);
  id.offset_nm.setZero(n);
  for (Eigen::Index j = 0; j < n; ++j) id.offset_nm[j] = offset_of(id.layout, id.consistent.pi, j);
  id.fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return id;
}

}  // namespace motion::ident
