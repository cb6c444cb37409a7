#include "control/compliant/model_fit.hpp"

#include <algorithm>
#include <cmath>

namespace motion::control {

namespace {

/// Least squares of eq. 6 with `na` = −1 for no A terms.
ModelFit fit(const std::vector<IoRecord>& records, int na, int nb, const Eigen::MatrixXd& s, double max_condition) {
  ModelFit out;
  out.max_condition = max_condition;
  const Eigen::Index p = s.cols();
  const Eigen::Index m = s.rows();
  if (nb < 0 || na < -1 || p == 0 || m == 0 || records.empty()) return out;
  const int history = std::max(nb, na);
  Eigen::Index rows = 0;
  for (const IoRecord& r : records) {
    if (r.input.rows() != p || r.output.rows() != m || r.input.cols() != r.output.cols()) return out;
    rows += std::max<Eigen::Index>(0, r.input.cols() - 1 - history);
  }
  const Eigen::Index columns = p * nb + m * (na + 1);
  if (columns == 0) return out;
  Eigen::MatrixXd phi(rows, columns);
  Eigen::MatrixXd target(rows, m);
  Eigen::Index row = 0;
  for (const IoRecord& r : records) {
    for (Eigen::Index k = history; k + 1 < r.input.cols(); ++k, ++row) {
      const Eigen::VectorXd working = s * r.input.col(k);
      for (int i = 1; i <= nb; ++i) phi.block(row, p * (i - 1), 1, p) = (r.input.col(k - i) - r.input.col(k)).transpose();
      for (int i = 0; i <= na; ++i) phi.block(row, p * nb + m * i, 1, m) = (r.output.col(k - i) - working).transpose();
      target.row(row) = (r.output.col(k + 1) - working).transpose();
    }
  }
  out.equations = rows;
  const LeastSquaresSolution ls = solve_least_squares(phi, target, max_condition);
  out.status = ls.status;
  out.condition_number = ls.condition_number;
  if (ls.status != FitStatus::kOk) return out;
  out.rms_residual = ls.rms_residual;
  ArxModel model;
  model.selection = s;
  for (int i = 1; i <= nb; ++i) model.b.push_back(ls.theta.block(p * (i - 1), 0, p, m).transpose());
  for (int i = 0; i <= na; ++i) model.a.push_back(ls.theta.block(p * nb + m * i, 0, m, m).transpose());
  out.model = std::move(model);
  return out;
}

}  // namespace

std::string ModelFit::describe() const { return motion::control::describe(status, condition_number, max_condition); }

ModelFit fit_fir(const std::vector<IoRecord>& records, int nb, const Eigen::MatrixXd& selection, double max_condition) {
  return fit(records, -1, nb, selection, max_condition);
}

ModelFit fit_fir_per_axis(const std::vector<IoRecord>& records, int nb, double max_condition) {
  ModelFit out;
  out.max_condition = max_condition;
  if (records.empty()) return out;
  const Eigen::Index p = records.front().input.rows();
  ArxModel model;
  model.selection = Eigen::MatrixXd::Identity(p, p);
  model.b.assign(static_cast<std::size_t>(std::max(nb, 0)), Eigen::MatrixXd::Zero(p, p));
  double residual_squares = 0.0;
  for (Eigen::Index a = 0; a < p; ++a) {
    std::vector<IoRecord> own;
    for (const IoRecord& r : records) {
      if (r.input.rows() != p || r.output.rows() != p) return out;
      own.push_back({r.input.row(a), r.output.row(a)});
    }
    const ModelFit f = fit_fir(own, nb, Eigen::MatrixXd::Identity(1, 1), max_condition);
    out.condition_number = std::max(out.condition_number, f.condition_number);
    out.equations += f.equations;
    out.status = f.status;
    if (!f.model) return out;
    for (int i = 0; i < nb; ++i) model.b[static_cast<std::size_t>(i)](a, a) = f.model->b[static_cast<std::size_t>(i)](0, 0);
    residual_squares += f.rms_residual * f.rms_residual;
  }
  out.rms_residual = std::sqrt(residual_squares / static_cast<double>(p));
  out.model = std::move(model);
  return out;
}

ModelFit fit_iir(const std::vector<IoRecord>& records, int na, int nb, const Eigen::MatrixXd& selection,
                 double max_condition) {
  if (na < 0) return ModelFit{};
  return fit(records, na, nb, selection, max_condition);
}

}  // namespace motion::control
