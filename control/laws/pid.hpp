#pragma once

#include "control/laws/controller.hpp"
#include "control/laws/friction_feedforward.hpp"
#include "control/models/dynamics_model.hpp"

namespace motion::control {

enum class AntiWindup : std::uint8_t {
  kNone,             ///< plain integration (for comparison only)
  kConditional,      ///< integrate only while unsaturated, or while the error unwinds the output
  kBackCalculation,  ///< feed the saturation excess back into the integrator with gain kaw
};

struct PidAxisGains {
  double kp = 0.0;   ///< N m / rad
  double ki = 0.0;   ///< N m / (rad s)
  double kd = 0.0;   ///< N m s / rad
  double kaw = 0.0;  ///< back-calculation gain (1/s); 0 picks sqrt(ki/kd) style default 1/Tt
  double kv = 0.0;   ///< velocity feedforward on q̇_ref (N m s / rad), e.g. the viscous friction
  double ka = 0.0;   ///< acceleration feedforward on q̈_ref (kg m²), an inertia without a model
};

struct PidConfig {
  PidAxisGains axis[kMaxJoints];
  JointVector torque_limit_nm;  ///< symmetric output limit per joint, > 0
  AntiWindup anti_windup = AntiWindup::kBackCalculation;
  bool gravity_feedforward = true;
  bool acceleration_feedforward = false;  ///< adds diag(M(q)) q̈_ref when a model is given
  FrictionFeedforwardConfig friction;     ///< τ̂f added to the output (off by default)
};

/// Independent-joint PID with anti-windup, output saturation and feedforward:
///   τ = sat(Kp e + I + Kd ė + ĝ(q) + kv q̇_ref + ka q̈_ref [+ M_ii q̈_ref] [+ τ̂f]),
///   İ = Ki e (+ kaw (τ_sat − τ) for back-calculation).
/// The integral state is kept in torque units so that both anti-windup rules act on it directly.
class PidController final : public Controller {
 public:
  /// `model` (may be null) gives the gravity feedforward; it must outlive the controller.
  /// Throws std::invalid_argument naming the axis and key for a gain that is negative or not
  /// finite, a torque limit that is not positive, or a size outside 1..kMaxJoints.
  PidController(Eigen::Index dof, const PidConfig& config, DynamicsModel* model);

  Eigen::Index dof() const noexcept override { return n_; }
  void reset(const JointState& state) noexcept override;
  LawStatus update(const JointReference& reference, const JointState& state, double dt_s,
                   JointVector& tau_nm) noexcept override;

  /// Swaps gains at a cycle boundary; the integral is kept (bumpless). Gains that the
  /// constructor would refuse are not taken: false, and the running gains stay. RT-safe.
  bool set_gains(const PidConfig& config) noexcept;
  const PidConfig& config() const noexcept { return config_; }
  const JointVector& integral() const noexcept { return integral_; }

 private:
  Eigen::Index n_;
  PidConfig config_;
  DynamicsModel* model_;
  JointVector integral_;
  JointVector gravity_;
  JointMatrix mass_;
  JointVector unsaturated_;  ///< this update's output before the clip, for the anti-windup rules
};

}  // namespace motion::control
