#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace motion::control {

/// Why a fit produced no model. A fit that is not kOk never hands out coefficients.
enum class FitStatus : std::uint8_t {
  kOk = 0,
  kTooFewSamples = 1,   ///< fewer equations than unknowns
  kPoorlyExcited = 2,   ///< the regressor's condition number exceeds the limit (too little excitation)
  kNonFinite = 3,       ///< NaN or Inf in the data
  kShapeMismatch = 4,   ///< records of different dimensions, or an order < 0
};

const char* to_string(FitStatus status) noexcept;

/// Default limit on the condition number of a fit's (column-equilibrated) regressor: 1/√ε of
/// double precision. Beyond it the normal equations of the problem lose every digit, and an
/// SVD solve would only pass the unexcited directions' noise into the coefficients.
inline constexpr double kDefaultMaxCondition = 6.7e7;

/// Θ minimising ‖Φ Θ − Y‖_F, solved by SVD after scaling each column of Φ to unit norm (so the
/// condition number measures excitation, not units). Set-up code; allocates.
struct LeastSquaresSolution {
  FitStatus status = FitStatus::kShapeMismatch;
  double condition_number = 0.0;  ///< σ_max / σ_min of the equilibrated Φ (∞ when a column is zero)
  double rms_residual = 0.0;      ///< √(‖ΦΘ − Y‖² / (rows · outputs)), when kOk
  Eigen::MatrixXd theta;          ///< columns × outputs, only when kOk
};

LeastSquaresSolution solve_least_squares(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& y,
                                         double max_condition = kDefaultMaxCondition);

/// "poorly excited: condition number 3.2e+12 > 6.7e+07" and the like, for reports.
std::string describe(FitStatus status, double condition_number, double max_condition);

}  // namespace motion::control
