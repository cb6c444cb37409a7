#include "control/compliant/command_correction.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/compliant/information_filter.hpp"

namespace motion::control {

Correction correct_command(const ArxModel& model, const Eigen::MatrixXd& error, const CorrectionOptions& options) {
  const Eigen::Index m = model.outputs();
  const Eigen::Index p = model.inputs();
  const Eigen::Index n = error.cols();
  if (error.rows() != m) throw std::invalid_argument("command correction: the error has the wrong number of rows");
  const Eigen::MatrixXd weight = options.weight.size() == 0 ? Eigen::MatrixXd::Identity(m, m) : options.weight;
  if (weight.rows() != m || weight.cols() != m) throw std::invalid_argument("command correction: weight must be m×m");
  if (!(options.prior_information > 0.0)) throw std::invalid_argument("command correction: prior_information must be > 0");
  Correction out;
  out.delta.setZero(p, n);
  if (n < 2) {
    out.ok = true;
    return out;
  }

  // H_0 = C₀, H_i = B_i: equation k sees Δ(k) … Δ(k − n_b).
  Eigen::MatrixXd a_sum = Eigen::MatrixXd::Zero(m, m);
  for (const auto& ai : model.a) a_sum += ai;
  Eigen::MatrixXd c0 = model.selection - a_sum * model.selection;
  for (const auto& bi : model.b) c0 -= bi;
  std::vector<Eigen::MatrixXd> h;
  h.push_back(c0);
  for (const auto& bi : model.b) h.push_back(bi);

  BandedInformationFilter filter(p, n, model.nb());
  filter.reset(options.prior_information);
  Eigen::MatrixXd rhs = error.rightCols(n - 1);
  for (int i = 0; i <= model.na(); ++i) {
    rhs.rightCols(n - 1 - i).noalias() -= model.a[static_cast<std::size_t>(i)] * error.leftCols(n - 1 - i);
  }
  filter.add_stationary_observations(h, rhs, weight);
  Eigen::VectorXd x;
  if (!filter.solve(x)) return out;
  out.delta = Eigen::Map<const Eigen::MatrixXd>(x.data(), p, n);
  // What the correction leaves of the equations.
  Eigen::MatrixXd left = rhs - c0 * out.delta.leftCols(n - 1);
  for (int i = 1; i <= model.nb() && i < n - 1; ++i) {
    left.rightCols(n - 1 - i).noalias() -= model.b[static_cast<std::size_t>(i - 1)] * out.delta.leftCols(n - 1 - i);
  }
  const double count = static_cast<double>(rhs.size());
  out.equation_rms = std::sqrt(rhs.squaredNorm() / count);
  out.residual_rms = std::sqrt(left.squaredNorm() / count);
  out.ok = true;
  return out;
}

}  // namespace motion::control
