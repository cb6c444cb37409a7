#pragma once

#include "control/models/dynamics_model.hpp"

namespace motion::control {

/// Most parameters a regressor may have (three per joint covers scale, bias and coupling).
inline constexpr int kMaxParams = 3 * kMaxJoints;

using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxParams, 1>;
using RegressorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxParams>;

/// A linear parameterisation of the dynamics in Slotine–Li form:
///   τ₀(q, q̇, v, a) + Y(q, q̇, v, a) π = M(q) a + C(q, q̇) v + g(q) + (terms linear in π),
/// with τ₀ the part the regressor knows without parameters (zero when Y carries the whole
/// model), so that with v = q̇ and a = q̈ it is the inverse dynamics. Allocation-free once built.
class Regressor {
 public:
  virtual ~Regressor() = default;
  virtual Eigen::Index dof() const noexcept = 0;
  virtual Eigen::Index parameters() const noexcept = 0;
  /// The nominal parameters π₀ (the model as given). Set-up and RT-safe.
  virtual void nominal(ParamVector& pi) const noexcept = 0;
  /// Y and τ₀ at one instant. RT-safe.
  virtual void compute(const JointVector& q, const JointVector& qd, const JointVector& v, const JointVector& a,
                       RegressorMatrix& y, JointVector& tau_known) noexcept = 0;
};

/// Which uncertainties the extended regressor models (the delta report's parameterisation).
struct ExtendedRegressorConfig {
  bool torque_scale = true;  ///< one factor per joint on the nominal torque (motor constant error)
  bool constant_bias = true;  ///< one constant torque per joint
  /// Velocity coupling: joint i's torque gets k_i q̇_{source}; −1 = none. Indices < dof.
  int coupling_source[kMaxJoints] = {-1, -1, -1, -1, -1, -1, -1, -1};
};

/// With τm = M̂ a + Ĉ(q, q̇) v + ĝ of a nominal model:
///   Y = [diag(τm) | I | coupling columns], τ₀ = 0,   π = [scale per joint (nominal 1); bias per
///   joint (0); coupling gain per coupled joint (0)];
/// without the scale columns the nominal model is the known part instead: τ₀ = τm.
class ExtendedRegressor final : public Regressor {
 public:
  /// Throws std::invalid_argument for a coupling source out of range or no feature chosen.
  /// `model` must outlive the regressor.
  ExtendedRegressor(DynamicsModel& model, const ExtendedRegressorConfig& config);

  Eigen::Index dof() const noexcept override { return n_; }
  Eigen::Index parameters() const noexcept override { return p_; }
  void nominal(ParamVector& pi) const noexcept override;
  void compute(const JointVector& q, const JointVector& qd, const JointVector& v, const JointVector& a,
               RegressorMatrix& y, JointVector& tau_known) noexcept override;

 private:
  DynamicsModel& model_;
  ExtendedRegressorConfig config_;
  Eigen::Index n_;
  Eigen::Index p_;
  JointMatrix m_, c_;
  JointVector g_, tau0_;
};

}  // namespace motion::control
