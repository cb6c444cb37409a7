#include "control/compliant/arx_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace motion::control {

Eigen::MatrixXd ArxModel::simulate(const Eigen::MatrixXd& u) const {
  if (u.rows() != inputs()) throw std::invalid_argument("arx model: the command has the wrong number of rows");
  const Eigen::Index n = u.cols();
  Eigen::MatrixXd y(outputs(), n);
  if (n == 0) return y;
  const Eigen::VectorXd rest = selection * u.col(0);
  Eigen::VectorXd working(outputs()), next(outputs());
  y.col(0) = rest;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    working.noalias() = selection * u.col(k);
    next = working;
    for (int i = 1; i <= nb(); ++i) {
      next.noalias() += b[static_cast<std::size_t>(i - 1)] * (u.col(std::max<Eigen::Index>(k - i, 0)) - u.col(k));
    }
    for (int i = 0; i <= na(); ++i) {
      const Eigen::MatrixXd& ai = a[static_cast<std::size_t>(i)];
      if (k - i >= 0) {
        next.noalias() += ai * (y.col(k - i) - working);
      } else {
        next.noalias() += ai * (rest - working);
      }
    }
    y.col(k + 1) = next;
  }
  return y;
}

Eigen::MatrixXcd ArxModel::frequency_response(double f_hz, double period_s) const {
  using C = std::complex<double>;
  const C z = std::exp(C(0.0, 2.0 * M_PI * f_hz * period_s));
  const Eigen::Index m = outputs();
  Eigen::MatrixXcd lhs = z * Eigen::MatrixXcd::Identity(m, m);
  Eigen::MatrixXd a_sum = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i <= na(); ++i) {
    lhs -= a[static_cast<std::size_t>(i)].cast<C>() * std::pow(z, -i);
    a_sum += a[static_cast<std::size_t>(i)];
  }
  Eigen::MatrixXd c0 = selection - a_sum * selection;
  for (const auto& bi : b) c0 -= bi;
  Eigen::MatrixXcd rhs = c0.cast<C>();
  for (int i = 1; i <= nb(); ++i) rhs += b[static_cast<std::size_t>(i - 1)].cast<C>() * std::pow(z, -i);
  return lhs.partialPivLu().solve(rhs);
}

}  // namespace motion::control
