#include "control/models/forward_dynamics.hpp"

#include <cmath>

#include "control/models/crba_kernel.hpp"
#include "control/models/dof_dispatch.hpp"
#include "control/models/rnea_kernel.hpp"

namespace motion::control {
namespace {

/// Solves M x = b for a symmetric positive-definite M of exactly N rows by Cholesky, M = L Lᵀ,
/// on the stack. The bounds are constants and every loop is unrolled, so the factor stays in
/// registers. Reads M's lower triangle.
template <int N>
void cholesky_solve(const Eigen::Matrix<double, N, N>& m, Eigen::Matrix<double, N, 1>& x) noexcept {
  double l[N][N];
  double inv_diag[N];
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j) {
    double d = m(j, j);
#pragma GCC unroll 8
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    inv_diag[j] = 1.0 / std::sqrt(d);
#pragma GCC unroll 8
    for (int i = j + 1; i < N; ++i) {
      double v = m(i, j);
#pragma GCC unroll 8
      for (int k = 0; k < j; ++k) v -= l[i][k] * l[j][k];
      l[i][j] = v * inv_diag[j];
    }
  }
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) {  // L y = b
    double v = x[i];
#pragma GCC unroll 8
    for (int k = 0; k < i; ++k) v -= l[i][k] * x[k];
    x[i] = v * inv_diag[i];
  }
#pragma GCC unroll 8
  for (int i = N - 1; i >= 0; --i) {  // Lᵀ x = y
    double v = x[i];
#pragma GCC unroll 8
    for (int k = i + 1; k < N; ++k) v -= l[k][i] * x[k];
    x[i] = v * inv_diag[i];
  }
}

}  // namespace

void ForwardDynamics::compute(const ChainModel& model, ChainData& data, const JointVector& q, const JointVector& qd,
                              const JointVector& tau, JointVector& qdd) noexcept {
  qdd.resize(model.dof());
  with_fixed_dof(model.dof(), [&](auto dof) {
    constexpr int n = decltype(dof)::value;
    using Matrix = Eigen::Matrix<double, n, n>;
    using Vector = Eigen::Matrix<double, n, 1>;
    // One set of joint transforms serves both M and the bias.
    dh_joint_transforms<n>(model.dh(), q, data);
    Matrix m;
    dh_crba<n>(model.dh(), data, m);
    Vector bias;
    dh_rnea<n, false>(model.dh(), data, qd, qd, true, bias);
    Vector x = tau.template head<n>() - bias;
    cholesky_solve<n>(m, x);
    qdd = x;
  });
}

}  // namespace motion::control
