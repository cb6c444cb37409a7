#include "control/flexible/flexible_scenario.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/flexible/bcd_law.hpp"
#include "control/flexible/egc_law.hpp"
#include "control/flexible/flexible_observer.hpp"
#include "control/flexible/flexible_plant.hpp"
#include "control/flexible/flexible_reference.hpp"
#include "control/flexible/pba_law.hpp"
#include "control/flexible/rigid_ctc_law.hpp"
#include "control/flexible/sgc_law.hpp"
#include "control/flexible/spm_law.hpp"
#include "control/trajectory/quintic.hpp"

namespace motion::control {

const char* law_name(LawKind law) noexcept {
  switch (law) {
    case LawKind::kSgc: return "sgc";
    case LawKind::kSpm: return "spm";
    case LawKind::kPba: return "pba";
    case LawKind::kBcd: return "bcd";
    case LawKind::kEgc: return "egc";
    case LawKind::kRigidCtc: return "rigid_ctc";
  }
  return "?";
}

std::unique_ptr<FlexibleController> make_law(LawKind law, const ElasticArm& arm, double period, double limit,
                                              double move_duration_s, bool rigid_on_motor) {
  const Vec2 lim(limit, limit);
  switch (law) {
    case LawKind::kSgc: return std::make_unique<SgcLaw>(arm, motor_pd_gains(arm, period, move_duration_s), lim);
    case LawKind::kSpm: return std::make_unique<SpmLaw>(arm, spm_gains(arm, period), lim);
    case LawKind::kPba: return std::make_unique<PbaLaw>(arm, pba_gains(arm, period), lim);
    case LawKind::kBcd: return std::make_unique<BcdLaw>(arm, bcd_gains(arm, period), lim);
    case LawKind::kEgc: return std::make_unique<EgcLaw>(arm, motor_pd_gains(arm, period, move_duration_s), lim);
    case LawKind::kRigidCtc: return std::make_unique<RigidCtcLaw>(arm, rigid_ctc_gains(arm, period), lim,
                                           rigid_on_motor ? RigidCtcLaw::Feedback::kMotor : RigidCtcLaw::Feedback::kLink);
  }
  throw std::invalid_argument("unknown law");
}

std::uint32_t sensors_for(LawKind law) noexcept {
  switch (law) {
    case LawKind::kSgc: return kMotorEncoder;
    case LawKind::kEgc: return kMotorEncoder | kLinkEncoder;
    case LawKind::kSpm: return kLinkEncoder | kTorqueSensor;
    case LawKind::kPba: return kMotorEncoder | kTorqueSensor;
    case LawKind::kBcd: return kMotorEncoder | kLinkEncoder;
    case LawKind::kRigidCtc: return kLinkEncoder;
  }
  return 0;
}

std::uint32_t sensors_for(LawKind law, bool rigid_ctc_on_motor) noexcept {
  return law == LawKind::kRigidCtc && rigid_ctc_on_motor ? kMotorEncoder : sensors_for(law);
}

std::string describe_sensors(std::uint32_t s) {
  std::string out;
  auto add = [&](const char* name) {
    if (!out.empty()) out += "+";
    out += name;
  };
  if (s & kMotorEncoder) add("motor_encoder");
  if (s & kLinkEncoder) add("link_encoder");
  if (s & kTorqueSensor) add("torque_sensor");
  return out.empty() ? "none" : out;
}

ScenarioResult run_scenario(LawKind law_kind, const ScenarioConfig& cfg) {
  if (!(cfg.control_period_s > 0.0 && cfg.duration_s > 0.0 && cfg.torque_limit_nm > 0.0)) {
    throw std::invalid_argument("scenario: period, duration and torque limit must be > 0");
  }
  ElasticArmParams params;
  params.k1 = params.k2 = cfg.stiffness_nm_per_rad;
  FlexibleTwoLinkPlant plant(params, cfg.plant_substep_s);
  const ElasticArm& arm = plant.model();
  auto law = make_law(law_kind, arm, cfg.control_period_s, cfg.torque_limit_nm, cfg.duration_s,
                      cfg.rigid_ctc_on_motor);

  JointVector q0 = JointVector::Zero(2), q1(2);
  q1 << cfg.goal_rad[0], cfg.goal_rad[1];
  QuinticTrajectory trajectory;
  trajectory.plan(q0, q1, cfg.duration_s);
  plant.reset_link(Vec2::Zero(), Vec2::Zero());

  ScenarioResult result;
  result.law = law_kind;
  result.stiffness = cfg.stiffness_nm_per_rad;
  result.needs = law->needs();
  result.sensors = cfg.measured ? sensors_for(law_kind, cfg.rigid_ctc_on_motor) : 0;

  SensorModel sensors(cfg.sensors);
  FlexibleObserver observer(arm, result.sensors, cfg.control_period_s, cfg.observer_bandwidth_rad_s);
  // The start error goes only to the sides the sensors give (directly, or through the torque
  // sensor): a side the observer never corrects keeps whatever error it starts with.
  const std::uint32_t s = result.sensors;
  const bool gives_theta = (s & kMotorEncoder) || ((s & kLinkEncoder) && (s & kTorqueSensor));
  const bool gives_q = (s & kLinkEncoder) || ((s & kMotorEncoder) && (s & kTorqueSensor));
  const Vec2 dq = Vec2::Constant(cfg.observer_start_error_rad);
  const Vec2 dv = Vec2::Constant(cfg.observer_start_error_rad_s);
  observer.reset(plant.link_position() + (gives_q ? dq : Vec2::Zero()), plant.link_velocity() + (gives_q ? dv : Vec2::Zero()),
                 plant.motor_position() + (gives_theta ? dq : Vec2::Zero()),
                 plant.motor_velocity() + (gives_theta ? dv : Vec2::Zero()));

  const long cycles = std::lround(cfg.duration_s / cfg.control_period_s);
  FlexibleReference ref;
  FlexibleState x;
  Vec2 tau = Vec2::Zero();
  Vec2 last_tau = Vec2::Zero();
  JointVector tau_j(2);
  Vec2 sum_sq = Vec2::Zero();
  long samples = 0;
  long saturated = 0;
  if (cfg.record) result.trace.reserve(static_cast<std::size_t>(cycles + 1));
  for (long k = 0; k <= cycles; ++k) {
    const double t = static_cast<double>(k) * cfg.control_period_s;
    sample_flexible_reference(trajectory, t, ref);
    const Vec2 err = plant.link_position() - ref.q;
    if (!err.allFinite()) {
      result.diverged = true;
      sum_sq = Vec2::Constant(std::numeric_limits<double>::infinity());
      break;
    }
    if (err.cwiseAbs().maxCoeff() > cfg.divergence_bound_rad) result.diverged = true;
    sum_sq += err.cwiseAbs2();
    ++samples;
    if (k == cycles) {
      if (cfg.record) result.trace.push_back({t, ref.q, plant.link_position(), last_tau, {}});
      break;
    }

    if (cfg.measured) {
      if (k > 0) observer.predict(last_tau);
      const SensorReadings r = sensors.sample(plant.motor_position(), plant.link_position(), plant.elastic_torque());
      observer.correct(r, x);
    } else {
      const LinkDerivatives d = arm.link_derivatives(plant.link_position(), plant.link_velocity(),
                                                     plant.motor_position(), plant.motor_velocity(), last_tau);
      x.theta = plant.motor_position();
      x.theta_d = plant.motor_velocity();
      x.q = plant.link_position();
      x.qd = plant.link_velocity();
      x.qdd = d.qdd;
      x.q3 = d.q3;
      x.tau_el = plant.elastic_torque();
      x.tau_el_d = plant.elastic_torque_rate();
    }
    const LawStatus status = law->update(ref, x, tau);
    if (status == LawStatus::kSaturated) ++saturated;
    if (status == LawStatus::kNonFinite) result.diverged = true;
    result.max_torque_nm = std::max(result.max_torque_nm, tau.cwiseAbs().maxCoeff());
    result.max_demanded_torque_nm = std::max(result.max_demanded_torque_nm, law->demanded().cwiseAbs().maxCoeff());
    if (cfg.record) {
      EstimateError error;
      if (cfg.measured) {
        error.theta = x.theta - plant.motor_position();
        error.theta_d = x.theta_d - plant.motor_velocity();
        error.q = x.q - plant.link_position();
        error.qd = x.qd - plant.link_velocity();
        error.tau_el = x.tau_el - plant.elastic_torque();
      }
      result.trace.push_back({t, ref.q, plant.link_position(), tau, error});
    }
    tau_j << tau[0], tau[1];
    plant.step(cfg.control_period_s, tau_j);
    last_tau = tau;
  }
  result.mse = sum_sq / static_cast<double>(samples > 0 ? samples : 1);
  result.saturated_fraction = static_cast<double>(saturated) / static_cast<double>(cycles);
  return result;
}

}  // namespace motion::control
