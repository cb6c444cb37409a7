#pragma once

#include <cstdint>

#include "control/flexible/flexible_controller.hpp"
#include "control/flexible/flexible_sensors.hpp"

namespace motion::control {

/// State observer for the elastic arm from the sensors a law is given. Each control period it
/// predicts with the model (RK4 over the period under the torque that was applied, which the
/// controller knows), then corrects each position it can form from the readings:
///   motor encoder → θ; link encoder → q; torque sensor with one encoder → the other side
///   through q = θ − K⁻¹τ_el.
/// Each corrected position/velocity pair gets a gain that puts its error poles, for the
/// discretised double integrator, as a double pole at z = e^{−ω_o T} (l1 = 1 − λ², l2 =
/// (1 − λ)²/T). The link derivatives q̈, q⁽³⁾ then follow from the estimated state through the
/// model; τ_el is the torque sensor's reading where there is one, else K(θ̂ − q̂).
/// update() is allocation-free and RT-safe.
class FlexibleObserver {
 public:
  FlexibleObserver(const ElasticArm& arm, std::uint32_t sensors, double period_s, double bandwidth_rad_s,
                   int substeps = 10) noexcept;
  /// Starts from a known state (the arm at rest where the run begins).
  void reset(const Vec2& q, const Vec2& qd, const Vec2& theta, const Vec2& theta_d) noexcept;
  /// Corrects with this cycle's readings and fills `out`. RT-safe.
  void correct(const SensorReadings& readings, FlexibleState& out) noexcept;
  /// Predicts to the next cycle under the torque applied during it. RT-safe.
  void predict(const Vec2& tau_applied) noexcept;

 private:
  void fill(const Vec2& tau_el, FlexibleState& out) const noexcept;

  ElasticArm arm_;
  std::uint32_t sensors_;
  double period_;
  int substeps_;
  double l1_;
  double l2_;
  Vec2 q_ = Vec2::Zero(), qd_ = Vec2::Zero(), th_ = Vec2::Zero(), thd_ = Vec2::Zero();
  Vec2 last_tau_ = Vec2::Zero();
};

}  // namespace motion::control
