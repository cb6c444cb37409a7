#pragma once

#include "control/flexible/elastic_arm.hpp"
#include "control/plants/plant.hpp"

namespace motion::control {

/// The elastic-joint 2-link arm as a simulated machine (`plant: flexible_2link`): eq. (3)
/// integrated by RK4 with internal substeps of at most `max_substep_s` (default 10⁻⁴ s, so
/// ≥ 10 kHz whatever period the caller steps with). The Plant view is the drive's: position()
/// and velocity() are the motor side θ, θ̇; the link side and the elastic torque have their own
/// accessors. All methods after construction are allocation-free and RT-safe.
class FlexibleTwoLinkPlant final : public Plant {
 public:
  /// Throws std::invalid_argument on a bad stiffness or substep.
  explicit FlexibleTwoLinkPlant(const ElasticArmParams& params = {}, double max_substep_s = 1e-4);

  Eigen::Index dof() const noexcept override { return 2; }
  /// Motor at θ with θ̇ (what the encoders report), link at rest relative to it in the static
  /// equilibrium G(q) + K(q − θ) = 0 with q̇ = θ̇: a braked or resting arm hangs in its springs.
  void reset(const JointVector& theta, const JointVector& theta_d) noexcept override;
  void step(double dt_s, const JointVector& tau_nm) noexcept override;
  const JointVector& position() const noexcept override { return theta_out_; }
  const JointVector& velocity() const noexcept override { return theta_d_out_; }
  double energy() noexcept override { return arm_.energy(q_, qd_, theta_, theta_d_); }

  /// Link at q with q̇, motor in the static equilibrium θ = q + K⁻¹G(q), θ̇ = q̇.
  void reset_link(const Vec2& q, const Vec2& qd) noexcept;
  /// Sets the full state.
  void set_state(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d) noexcept;

  const Vec2& link_position() const noexcept { return q_; }
  const Vec2& link_velocity() const noexcept { return qd_; }
  const Vec2& motor_position() const noexcept { return theta_; }
  const Vec2& motor_velocity() const noexcept { return theta_d_; }
  /// τ_el = K(θ − q), what a joint torque sensor measures (N m), and its rate.
  Vec2 elastic_torque() const noexcept { return arm_.stiffness() * (theta_ - q_); }
  Vec2 elastic_torque_rate() const noexcept { return arm_.stiffness() * (theta_d_ - qd_); }
  const ElasticArm& model() const noexcept { return arm_; }

 private:
  using State = Eigen::Matrix<double, 8, 1>;
  State derivative(const State& x, const Vec2& tau) const noexcept;
  void rk4(double h, const Vec2& tau) noexcept;
  void publish() noexcept;

  ElasticArm arm_;
  double max_substep_s_;
  Vec2 q_ = Vec2::Zero();
  Vec2 qd_ = Vec2::Zero();
  Vec2 theta_ = Vec2::Zero();
  Vec2 theta_d_ = Vec2::Zero();
  JointVector theta_out_;
  JointVector theta_d_out_;
};

}  // namespace motion::control
