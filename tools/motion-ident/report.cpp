#include "tools/motion-ident/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/identification/chain_regressor.hpp"
#include "control/identification/least_squares_fit.hpp"
#include "control/identification/physical_parameters.hpp"

namespace motion::ident_tool {

namespace {

std::string cell(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%12.5g", v);
  return text;
}

std::string blank() { return std::string(12, ' ') + "-"; }

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string base_parameter_table(const ident::Identification& id, const control::ChainModel& nominal,
                                 const control::ChainModel* truth, const control::JointVector* true_offset_nm) {
  const Eigen::VectorXd nominal_b = id.base.from_full(ident::parameters_of(nominal, id.layout));
  Eigen::VectorXd true_b;
  if (truth != nullptr) true_b = id.base.from_full(ident::parameters_of(*truth, id.layout, true_offset_nm));
  std::string out = padded("base parameter", 16) + "        true     nominal   estimated       ±1σ  consistent\n";
  for (Eigen::Index k = 0; k < id.base.size(); ++k) {
    out += padded("b" + std::to_string(k + 1) + " " + id.base.name(id.layout, k), 16);
    out += truth != nullptr ? cell(true_b[k]) : blank();
    out += cell(nominal_b[k]) + cell(id.estimate.base[k]) + cell(std::sqrt(id.estimate.covariance(k, k))) +
           cell(id.consistent.base[k]) + "\n";
  }
  return out;
}

std::string joint_term_table(const ident::Identification& id, const control::ChainModel& nominal,
                             const control::ChainModel* truth, const control::JointVector* true_offset_nm) {
  const control::ChainModel& model = *id.model;
  std::string out = padded("joint", 22) + "term           true     nominal  identified\n";
  for (Eigen::Index j = 0; j < model.dof(); ++j) {
    struct Row {
      const char* name;
      double truth, nominal, identified;
    };
    const control::FrictionParams& fi = model.spec(j).friction;
    const control::FrictionParams& fn = nominal.spec(j).friction;
    const control::FrictionParams ft = truth != nullptr ? truth->spec(j).friction : control::FrictionParams{};
    const Row rows[] = {
        {"coulomb N m", ft.coulomb_nm, fn.coulomb_nm, fi.coulomb_nm},
        {"viscous N m s", ft.viscous_nm_s, fn.viscous_nm_s, fi.viscous_nm_s},
        {"offset N m", true_offset_nm != nullptr ? (*true_offset_nm)[j] : 0.0, 0.0, id.offset_nm[j]},
        {"armature kg m2", truth != nullptr ? truth->armature(j) : 0.0, nominal.armature(j), model.armature(j)},
    };
    for (const Row& r : rows) {
      out += padded(model.spec(j).name, 22) + padded(r.name, 14) + (truth != nullptr ? cell(r.truth) : blank()) + cell(r.nominal) +
             cell(r.identified) + "\n";
    }
  }
  return out;
}

std::string torque_fit_table(const std::vector<ident::JointFit>& fits, const control::ChainModel& model) {
  std::string out = padded("joint", 22) + " rms torque  rms error          R²\n";
  for (std::size_t j = 0; j < fits.size(); ++j) {
    out += padded(model.spec(static_cast<Eigen::Index>(j)).name, 22) + cell(fits[j].rms_measured_nm) + cell(fits[j].rms_error_nm);
    char r2[32];
    std::snprintf(r2, sizeof r2, "%12.6f\n", fits[j].r_squared);
    out += r2;
  }
  return out;
}

std::vector<double> predicted_rigid_error(const ident::Identification& id, const control::ChainModel& nominal,
                                          const ident::IdentificationSamples& samples, const Eigen::MatrixXd& rigid_nm) {
  ident::ChainRegressor regressor(nominal, id.layout);
  const Eigen::MatrixXd y = ident::stacked_base_regressor(regressor, id.base, samples);
  const Eigen::Index n = nominal.dof();
  // Zero the columns of friction and armature: what is left maps the covariance to the
  // rigid-body torque alone.
  Eigen::MatrixXd y_rigid = y;
  for (Eigen::Index c = 0; c < id.base.size(); ++c) {
    const std::string name = id.base.name(id.layout, c);
    if (name.front() == 'f' || name.rfind("ia", 0) == 0) y_rigid.col(c).setZero();
  }
  const Eigen::MatrixXd spread = (y_rigid * id.estimate.covariance).cwiseProduct(y_rigid);  // row k·n+j: y C yᵀ by terms
  std::vector<double> out;
  for (Eigen::Index j = 0; j < n; ++j) {
    double var = 0.0;
    for (Eigen::Index k = 0; k < samples.rows(); ++k) var += spread.row(k * n + j).sum();
    var /= static_cast<double>(std::max<Eigen::Index>(samples.rows(), 1));
    const double level = rigid_nm.col(j).norm() / std::sqrt(static_cast<double>(std::max<Eigen::Index>(rigid_nm.rows(), 1)));
    out.push_back(std::sqrt(std::max(var, 0.0)) / level);
  }
  return out;
}

}  // namespace motion::ident_tool
