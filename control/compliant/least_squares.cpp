#include "control/compliant/least_squares.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/SVD>

namespace motion::control {

const char* to_string(FitStatus status) noexcept {
  switch (status) {
    case FitStatus::kOk: return "ok";
    case FitStatus::kTooFewSamples: return "too few samples";
    case FitStatus::kPoorlyExcited: return "poorly excited";
    case FitStatus::kNonFinite: return "non-finite data";
    case FitStatus::kShapeMismatch: return "inconsistent dimensions";
  }
  return "unknown";
}

std::string describe(FitStatus status, double condition_number, double max_condition) {
  char buf[160];
  if (status == FitStatus::kPoorlyExcited) {
    std::snprintf(buf, sizeof buf, "%s: condition number %.3g > %.3g", to_string(status), condition_number, max_condition);
  } else {
    std::snprintf(buf, sizeof buf, "%s (condition number %.3g)", to_string(status), condition_number);
  }
  return buf;
}

LeastSquaresSolution solve_least_squares(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& y, double max_condition) {
  LeastSquaresSolution out;
  if (phi.rows() != y.rows() || phi.cols() == 0 || y.cols() == 0) return out;
  if (!phi.allFinite() || !y.allFinite()) {
    out.status = FitStatus::kNonFinite;
    return out;
  }
  if (phi.rows() < phi.cols()) {
    out.status = FitStatus::kTooFewSamples;
    return out;
  }
  Eigen::VectorXd scale = phi.colwise().norm().transpose();
  if (scale.minCoeff() <= 0.0) {
    out.status = FitStatus::kPoorlyExcited;
    out.condition_number = std::numeric_limits<double>::infinity();
    return out;
  }
  const Eigen::MatrixXd equilibrated = phi * scale.cwiseInverse().asDiagonal();
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(equilibrated, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sigma = svd.singularValues();
  out.condition_number = sigma(sigma.size() - 1) > 0.0 ? sigma(0) / sigma(sigma.size() - 1)
                                                       : std::numeric_limits<double>::infinity();
  if (!(out.condition_number <= max_condition)) {
    out.status = FitStatus::kPoorlyExcited;
    return out;
  }
  out.theta = scale.cwiseInverse().asDiagonal() * svd.solve(y);
  out.rms_residual = std::sqrt((phi * out.theta - y).squaredNorm() / static_cast<double>(y.size()));
  out.status = FitStatus::kOk;
  return out;
}

}  // namespace motion::control
