#include "control/identification/torque_validation.hpp"

#include <cmath>
#include <stdexcept>

#include "control/models/rnea.hpp"

namespace motion::ident {

std::vector<JointFit> compare_torques(const Eigen::MatrixXd& measured, const Eigen::MatrixXd& predicted) {
  if (measured.rows() != predicted.rows() || measured.cols() != predicted.cols() || measured.rows() == 0) {
    throw std::invalid_argument("torque comparison: shapes differ or no samples");
  }
  const auto rows = static_cast<double>(measured.rows());
  std::vector<JointFit> out;
  for (Eigen::Index j = 0; j < measured.cols(); ++j) {
    const Eigen::VectorXd m = measured.col(j);
    const Eigen::VectorXd e = m - predicted.col(j);
    JointFit f;
    f.rms_error_nm = std::sqrt(e.squaredNorm() / rows);
    f.rms_measured_nm = std::sqrt(m.squaredNorm() / rows);
    const double ss_tot = (m.array() - m.mean()).square().sum();
    f.r_squared = ss_tot > 0.0 ? 1.0 - e.squaredNorm() / ss_tot : 0.0;
    out.push_back(f);
  }
  return out;
}

namespace {

Eigen::MatrixXd torque(const control::ChainModel& model, const IdentificationSamples& s, bool friction,
                       const control::JointVector* offset_nm) {
  control::ChainData data(model);
  const Eigen::Index n = model.dof();
  Eigen::MatrixXd out(s.rows(), n);
  control::JointVector q(n), qd(n), qdd(n), tau(n);
  for (Eigen::Index k = 0; k < s.rows(); ++k) {
    q = s.q.row(k).transpose();
    qd = s.qd.row(k).transpose();
    qdd = s.qdd.row(k).transpose();
    control::rnea(model, data, q, qd, qdd, tau);
    for (Eigen::Index j = 0; j < n && friction; ++j) {
      tau[j] += model.spec(j).friction.torque(qd[j]) + (offset_nm != nullptr ? (*offset_nm)[j] : 0.0);
    }
    out.row(k) = tau.transpose();
  }
  return out;
}

}  // namespace

Eigen::MatrixXd predicted_torque(const control::ChainModel& model, const IdentificationSamples& s,
                                 const control::JointVector* offset_nm) {
  return torque(model, s, true, offset_nm);
}

Eigen::MatrixXd rigid_body_torque(const control::ChainModel& model, const IdentificationSamples& s) {
  return torque(model, s, false, nullptr);
}

}  // namespace motion::ident
