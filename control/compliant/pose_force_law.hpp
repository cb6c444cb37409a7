#pragma once

#include <array>
#include <cstdint>

#include "control/compliant/tool_inertia.hpp"

namespace motion::control {

/// How the sensed contact displacement enters the desired pose.
enum class ContactDisplacement : std::uint8_t {
  /// The reference scheme's eq. 2 as printed, x_t = x_a + (s_a − s_d), s_d = C_t f_d: steady at
  /// s_ac = C_t f_d, i.e. the force C_t/C_s f_d — f_d only where the object is rigid (C_t = C_s).
  kSensor,
  /// The sensed displacement scaled to the whole contact's, C_t C_s⁻¹ s_ac (the sensor's and
  /// the object's deflection together, the latter from the sensed force): x_t = x_a + C_t C_s⁻¹
  /// s_ac − s_d = x_a + C_t (f̂ − f_d). Steady at f̂ = f_d for any object compliance, and a
  /// dead-beat step when C_t is right. Equal to kSensor for a rigid object.
  kTotal,
};

/// Force control by computing the desired pose from the sensed displacement (the reference scheme's eq.
/// 2–4), for the translations of the tool centre point:
///   ŝ_af = s₀ + G ẍ_a                     the free-space part, from the identified tool inertia
///   ŝ_ac = s_a − ŝ_af                     the contact part
///   x_d  = x_a + g ŝ_ac − C_t f_d          g = C_t C_s⁻¹ (kTotal) or 1 (kSensor)
///   x_t  = x_d + ŝ_af                      eq. 2, so that x_a + ŝ_af = x_t is eq. 4
/// on the force-controlled axes, x_d = x_t = x_r (the reference) on the others. x_d is what the
/// position levels below are asked to reach; its rate is limited to `max_speed_m_s` (the
/// approach speed: in free space ŝ_ac = 0 and x_d runs towards the object). Compliances are
/// diagonal in base axes; f is the force on the tool, with the sign of s (the distance
/// convention: a table below the tool pushes it up, f_z > 0, s_z > 0).
struct PoseForceLawConfig {
  Vec3 sensor_compliance_m_n = Vec3::Constant(2.5e-5);     ///< Ĉ_s, > 0
  Vec3 environment_compliance_m_n = Vec3::Zero();          ///< Ĉ_env at the contact, ≥ 0
  std::array<bool, 3> force_axes{false, false, true};      ///< which translations regulate force
  double max_speed_m_s = 0.005;                            ///< > 0
  double period_s = 0.004;                                 ///< > 0
  ContactDisplacement form = ContactDisplacement::kTotal;
  ToolInertia tool;
};

struct PoseForceLawOutput {
  Vec3 target_m = Vec3::Zero();        ///< x_t
  Vec3 command_m = Vec3::Zero();       ///< x_d, rate-limited
  Vec3 sensed_force_n = Vec3::Zero();  ///< f̂ = Ĉ_s⁻¹ ŝ_ac
  Vec3 free_space_m = Vec3::Zero();    ///< ŝ_af (translations)
};

class PoseForceLaw {
 public:
  /// Throws std::invalid_argument naming the first invalid parameter.
  explicit PoseForceLaw(const PoseForceLawConfig& config);

  const PoseForceLawConfig& config() const noexcept { return config_; }
  /// C_t = C_s + C_env (diagonal).
  Vec3 total_compliance() const noexcept { return config_.sensor_compliance_m_n + config_.environment_compliance_m_n; }

  /// Starts from the arm at rest at `arm_m`. RT-safe.
  void reset(const Vec3& arm_m) noexcept;
  /// Turns force control of translation `axis` on or off; switched on, its command starts at
  /// `from_m` (the position the axis was commanded last), so the switch is bumpless. RT-safe.
  void set_force_axis(int axis, bool on, double from_m) noexcept;
  /// The approach speed (rate limit of x_d), > 0; others are ignored. RT-safe.
  void set_max_speed(double speed_m_s) noexcept;
  /// One cycle: x_a, s_a (translation first), the arm's acceleration averaged as the tool
  /// inertia was identified (WindowedAcceleration with its span), the reference x_r and the
  /// desired force f_d. RT-safe, allocation-free; non-finite input holds the last
  /// command (and returns false).
  bool update(const Vec3& arm_m, const Vec6& displacement, const Vec3& arm_acceleration_m_s2, const Vec3& reference_m,
              const Vec3& desired_force_n, PoseForceLawOutput& out) noexcept;

 private:
  PoseForceLawConfig config_;
  Vec3 command_ = Vec3::Zero();
};

}  // namespace motion::control
