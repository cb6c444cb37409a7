#include "tools/motion-sim/delta_study.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "control/estimation/velocity_observer.hpp"
#include "control/kinematics/delta3_kinematics.hpp"
#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/laws/pid.hpp"
#include "control/laws/robust_ctc.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "control/models/one_link_arms.hpp"
#include "control/plants/delta3_plant.hpp"
#include "control/trajectory/cartesian_trajectory.hpp"
#include "tools/motion-sim/disturbed_plant.hpp"

namespace motion::sim {
namespace {

using control::JointVector;
using control::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr int kJoints = 3;
constexpr double kNaturalFrequency = 20.0;  // rad/s, every law's design bandwidth (as `motion-sim tracking`)
constexpr double kEncoderCounts = 131072.0;  // 17 bit
// The report's circle (its code: x = 0.5 sin t, y = 0.5 cos t at z = −3, in units of 0.2 m here).
constexpr double kCircleRadius_m = 0.1;
constexpr double kCircleHeight_m = -0.6;
constexpr double kCircleRate_rad_s = 1.0;
// The report's nominal upper arm, what the controller believes: m, r, B (its I = m r²).
constexpr double kNominalArmMass_kg = 0.12;
constexpr double kNominalArmCom_m = 0.11;
constexpr double kNominalViscous_nm_s = 0.15;
// The report's modelled coupling: joint 1 feels q̇3, joint 2 feels q̇1, joint 3 feels q̇2.
constexpr int kCouplingSource[kJoints] = {2, 0, 1};
// Disturbance sizes, as shares of the nominal model's peak gravity torque τ_g on the circle.
constexpr double kBiasShare = 0.25;
constexpr double kNoisePerBias = 2.0 / 3.0;  // the report's normrnd(3, 2)
// The coupling is a velocity feedback between joints: sized against the joint's own viscous
// friction B it acts like, twice it (one of the modes of a cyclic coupling k feels −k of damping).
constexpr double kCouplingPerViscous = 2.0;
constexpr double kRobustShare = 0.5;         // the robust law's stated bound per joint

/// The report's circle traced by the delta's own kinematics, at constant rate from t = 0.
struct Circle {
  Circle(const control::Delta3Geometry& geometry, double duration_s)
      : kin(geometry),
        curve(control::CartesianCurve::circle(Vec3(0.0, 0.0, kCircleHeight_m), kCircleRadius_m, Vec3(0.0, 0.0, -1.0),
                                              Vec3(0.0, 1.0, 0.0), kCircleRate_rad_s * duration_s)),
        law(make_law(curve, duration_s)),
        trajectory(kin, curve, law) {
    const control::PathCheck check = trajectory.check(start());
    if (check.status != control::KinematicsStatus::kOk) {
      throw std::invalid_argument("delta: the report's circle is refused: " + control::describe(check));
    }
  }
  static control::ArcTimeLaw make_law(const control::CartesianCurve& curve, double duration_s) {
    control::ArcTimeLaw l;
    if (l.plan_constant_speed(curve.length_m(), kCircleRate_rad_s * kCircleRadius_m) != control::PlanStatus::kOk ||
        std::abs(l.duration() - duration_s) > 1e-9) {
      throw std::invalid_argument("delta: bad circle duration");
    }
    return l;
  }
  JointVector start() {
    Vec3 theta;
    if (kin.inverse_position(curve.at(0.0).position_m, theta) != control::KinematicsStatus::kOk) {
      throw std::invalid_argument("delta: the circle's start is out of reach");
    }
    JointVector q(kJoints);
    q = theta;
    return q;
  }
  control::Delta3Kinematics kin;
  control::CartesianCurve curve;
  control::ArcTimeLaw law;
  control::CartesianTrajectory trajectory;
};

control::Delta3Inertia nominal_inertia(const control::Delta3Robot& robot) {
  control::Delta3Inertia n = robot.inertia;
  n.upper_arm_mass_kg = kNominalArmMass_kg;
  n.upper_arm_com_m = kNominalArmCom_m;
  n.upper_arm_inertia_kgm2 = kNominalArmMass_kg * kNominalArmCom_m * kNominalArmCom_m;
  return n;
}

/// The model a condition hands the laws (and the observer), and the viscous friction it believes.
struct Belief {
  std::unique_ptr<control::DynamicsModel> model;
  double viscous_nm_s;
};

Belief belief(const control::Delta3Robot& robot, const std::string& condition) {
  if (condition == "ideal") {
    return {std::make_unique<control::Delta3RigidModel>(robot.geometry, robot.inertia), robot.joint_friction.viscous_nm_s};
  }
  if (condition == "noise_bias" || condition == "coupling") {
    return {std::make_unique<control::Delta3RigidModel>(robot.geometry, nominal_inertia(robot)), kNominalViscous_nm_s};
  }
  if (condition == "simplified_model") {
    control::OneLinkArm arm;
    arm.inertia_kgm2 = kNominalArmMass_kg * kNominalArmCom_m * kNominalArmCom_m;
    arm.mass_kg = kNominalArmMass_kg;
    arm.com_m = kNominalArmCom_m;
    arm.viscous_nm_s = kNominalViscous_nm_s;
    const control::OneLinkArm arms[kJoints] = {arm, arm, arm};
    return {std::make_unique<control::OneLinkArms>(arms, kJoints, robot.inertia.gravity_m_s2), kNominalViscous_nm_s};
  }
  throw std::invalid_argument("delta: unknown condition '" + condition + "'");
}

/// Peaks on the circle that size the disturbances and bounds: the nominal model's gravity
/// torque τ_g and the reference's joint speed (both over every joint).
struct Peaks {
  double gravity_nm = 0.0;
  double speed_rad_s = 0.0;
};

Peaks circle_peaks(const control::Delta3Robot& robot, const DeltaOptions& opt) {
  Circle circle(robot.geometry, opt.duration_s);
  control::Delta3RigidModel nominal(robot.geometry, nominal_inertia(robot));
  Peaks p;
  control::JointReference ref;
  JointVector g;
  for (double t = 0.0; t <= opt.duration_s; t += opt.period_s) {
    circle.trajectory.sample(t, ref);
    nominal.gravity(ref.position, g);
    p.gravity_nm = std::fmax(p.gravity_nm, g.cwiseAbs().maxCoeff());
    p.speed_rad_s = std::fmax(p.speed_rad_s, ref.velocity.cwiseAbs().maxCoeff());
  }
  return p;
}

Disturbance disturbance(const std::string& condition, const Peaks& peaks, double viscous_nm_s) {
  Disturbance d;
  d.bias_nm = JointVector::Zero(kJoints);
  d.noise_sigma_nm = JointVector::Zero(kJoints);
  d.coupling_gain = JointVector::Zero(kJoints);
  if (condition == "noise_bias") {
    d.bias_nm.setConstant(kBiasShare * peaks.gravity_nm);
    d.noise_sigma_nm.setConstant(kNoisePerBias * kBiasShare * peaks.gravity_nm);
  } else if (condition == "coupling") {
    for (int i = 0; i < kJoints; ++i) {
      d.coupling_source[i] = kCouplingSource[i];
      d.coupling_gain[i] = kCouplingPerViscous * viscous_nm_s;
    }
  }
  return d;
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

}  // namespace

const std::vector<std::string>& delta_laws() {
  static const std::vector<std::string> laws = {"pid", "ctc", "robust", "adaptive"};
  return laws;
}

const std::vector<std::string>& delta_conditions() {
  static const std::vector<std::string> conditions = {"ideal", "noise_bias", "coupling", "simplified_model"};
  return conditions;
}

std::string delta_trajectory_description() {
  return "the report's circle: radius " + num(kCircleRadius_m) + " m about (0, 0, " + num(kCircleHeight_m) +
         ") m, x = r sin(t), y = r cos(t) at " + num(kCircleRate_rad_s) +
         " rad/s from t = 0, mapped through the delta-3 IK every cycle; joints start at 0 at rest (the report's)";
}

std::string delta_condition_description(const std::string& condition) {
  if (condition == "ideal") return "no disturbance; the laws are handed the plant's exact model (b) and friction";
  if (condition == "noise_bias") {
    return "torque bias " + num(kBiasShare) + " tau_g + Gaussian noise sigma " + num(kNoisePerBias * kBiasShare) +
           " tau_g per cycle; the laws' model is (b) with the report's nominal upper arm (m 0.12 kg, r 0.11 m, B 0.15)";
  }
  if (condition == "coupling") {
    return "joint i feels k qd_j (j = 3, 1, 2), k = " + num(kCouplingPerViscous) +
           " x the plant's viscous friction (the adaptive regressor models it); nominal model (b) as noise_bias";
  }
  if (condition == "simplified_model") {
    return "no disturbance; the laws' model is the report's simplified model (a): independent 1-R arms, nominal m, r, B";
  }
  throw std::invalid_argument("delta: unknown condition '" + condition + "'");
}

std::string delta_design_description(const control::Delta3Robot& robot, const DeltaOptions& opt) {
  const Peaks p = circle_peaks(robot, opt);
  std::ostringstream os;
  os << "design: wn = " << kNaturalFrequency << " rad/s, zeta = 1 for every law; PID Kp = M_ii wn^2, Kd = 2 M_ii wn, "
     << "Ki = 0.02 M_ii wn^3 (M_ii of the law's model at the circle's start); robust and adaptive Lambda = wn, "
     << "K = 2 M_ii wn; robust rho = sqrt(3) * " << kRobustShare << " tau_g, epsilon = rho / min K; adaptive Gamma: "
     << "bias K Lambda / 10, scale (K Lambda / 10) / tau_g^2, coupling (K Lambda / 10) / qd_max^2; "
     << "tau_g = " << num(p.gravity_nm) << " N m (nominal model's peak gravity torque on the circle), qd_max = "
     << num(p.speed_rad_s) << " rad/s; torque limit " << robot.effort_limit_nm << " N m";
  return os.str();
}

DeltaRun run_delta(const control::Delta3Robot& robot, const std::string& law_name, const std::string& condition_name,
                   const DeltaOptions& opt) {
  const Peaks peaks = circle_peaks(robot, opt);
  Circle circle(robot.geometry, opt.duration_s);
  control::Delta3Plant delta(robot);
  const Disturbance applied = disturbance(condition_name, peaks, robot.joint_friction.viscous_nm_s);
  DisturbedPlant plant(delta, applied, opt.seed);
  control::Delta3RigidModel truth(robot.geometry, robot.inertia);
  control::JointFriction true_friction;
  for (int i = 0; i < kJoints; ++i) true_friction.joint[i] = robot.joint_friction;

  Belief law_belief = belief(robot, condition_name);
  Belief observer_belief = belief(robot, condition_name);
  control::DynamicsModel& model = *law_belief.model;
  control::FrictionFeedforwardConfig friction;
  friction.enabled = true;
  for (int i = 0; i < kJoints; ++i) friction.friction.joint[i].viscous_nm_s = law_belief.viscous_nm_s;

  control::VelocityObserverConfig observer_config;
  observer_config.bandwidth_rad_s = 300.0;
  observer_config.friction = friction.friction;
  control::VelocityObserver observer(*observer_belief.model, observer_config, opt.period_s);

  control::JointReference ref;
  circle.trajectory.sample(0.0, ref);
  control::JointMatrix m0;
  model.mass_matrix(ref.position, m0);
  const double wn = kNaturalFrequency;
  const JointVector limit = JointVector::Constant(kJoints, robot.effort_limit_nm);
  double k_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kJoints; ++i) k_min = std::fmin(k_min, 2.0 * m0(i, i) * wn);

  control::ExtendedRegressorConfig adaptive_regressor_config;
  for (int i = 0; i < kJoints; ++i) adaptive_regressor_config.coupling_source[i] = kCouplingSource[i];
  control::ExtendedRegressor adaptive_regressor(model, adaptive_regressor_config);
  control::ExtendedRegressorConfig robust_regressor_config;
  robust_regressor_config.torque_scale = false;  // bias columns only: ρ bounds a torque, as a torque
  control::ExtendedRegressor robust_regressor(model, robust_regressor_config);

  std::unique_ptr<control::Controller> law;
  control::PassivityAxisGains passivity[kJoints];
  for (int i = 0; i < kJoints; ++i) passivity[i] = {wn, 2.0 * m0(i, i) * wn};
  if (law_name == "pid") {
    control::PidConfig c;
    c.torque_limit_nm = limit;
    c.friction = friction;
    for (int i = 0; i < kJoints; ++i) {
      const double mi = m0(i, i);
      c.axis[i].kp = mi * wn * wn;
      c.axis[i].kd = 2.0 * mi * wn;
      c.axis[i].ki = 0.02 * mi * wn * wn * wn;
    }
    law = std::make_unique<control::PidController>(kJoints, c, &model);
  } else if (law_name == "ctc") {
    control::CtcConfig c;
    c.torque_limit_nm = limit;
    c.friction = friction;
    for (auto& a : c.axis) a = {wn, 1.0};
    law = std::make_unique<control::ComputedTorqueController>(model, c);
  } else if (law_name == "robust") {
    control::RobustCtcConfig c;
    c.torque_limit_nm = limit;
    c.friction = friction;
    for (int i = 0; i < kJoints; ++i) c.axis[i] = passivity[i];
    c.rho = std::sqrt(3.0) * kRobustShare * peaks.gravity_nm;
    c.epsilon = c.rho / k_min;
    law = std::make_unique<control::RobustCtcController>(robust_regressor, c);
  } else if (law_name == "adaptive") {
    control::AdaptiveCtcConfig c;
    c.torque_limit_nm = limit;
    c.friction = friction;
    for (int i = 0; i < kJoints; ++i) c.axis[i] = passivity[i];
    c.adaptation_gain.resize(adaptive_regressor.parameters());
    for (int i = 0; i < kJoints; ++i) {
      const double bias_gain = passivity[i].k_nm_s * passivity[i].lambda_rad_s / 10.0;
      c.adaptation_gain[i] = bias_gain / (peaks.gravity_nm * peaks.gravity_nm);
      c.adaptation_gain[kJoints + i] = bias_gain;
      c.adaptation_gain[2 * kJoints + i] = bias_gain / (peaks.speed_rad_s * peaks.speed_rad_s);
    }
    law = std::make_unique<control::AdaptiveCtcController>(adaptive_regressor, c);
  } else {
    throw std::invalid_argument("delta: unknown law '" + law_name + "'");
  }

  const JointVector q0 = JointVector::Zero(kJoints);
  delta.reset(q0, JointVector::Zero(kJoints));
  observer.reset(q0, JointVector::Zero(kJoints));
  law->reset(control::JointState{q0, JointVector::Zero(kJoints)});

  DeltaRun run;
  run.law = law_name;
  run.condition = condition_name;
  run.mse_rad2.assign(kJoints, 0.0);
  const bool bound_wanted = law_name == "robust" && condition_name != "noise_bias";  // needs the torque the world adds
  double sup_d = 0.0, kappa = 1.0, path_sq = 0.0;
  long path_samples = 0;
  const long cycles = std::lround(opt.duration_s / opt.period_s);
  const double quantum = 2.0 * kPi / kEncoderCounts;
  control::JointState state;
  state.resize(kJoints);
  JointVector tau = JointVector::Zero(kJoints), measured(kJoints);
  control::JointMatrix mt, ct;
  JointVector gt, ft;
  for (long k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * opt.period_s;
    const JointVector& q = delta.position();
    for (int i = 0; i < kJoints; ++i) measured[i] = quantum * std::round(q[i] / quantum);
    if (k > 0) observer.update(measured, tau);
    state.position = measured;
    state.velocity = observer.velocity();
    if (circle.trajectory.sample(t, ref) != control::KinematicsStatus::kOk) {
      throw std::invalid_argument("delta: the accepted circle failed in the cycle");
    }
    if (law->update(ref, state, opt.period_s, tau) == control::LawStatus::kNonFinite) {
      run.finite = false;
      break;
    }
    Vec3 p, v, a, actual;
    circle.trajectory.desired(t, p, v, a);
    if (delta.tcp_position(actual) != control::KinematicsStatus::kOk) {
      run.finite = false;
      break;
    }
    for (int i = 0; i < kJoints; ++i) {
      const double e = ref.position[i] - q[i];
      run.mse_rad2[i] += e * e;
      if (t >= opt.settle_s) run.max_error_settled_rad = std::fmax(run.max_error_settled_rad, std::abs(e));
    }
    if (t >= opt.settle_s) {
      const double err_mm = 1e3 * (actual - p).norm();
      path_sq += err_mm * err_mm;
      ++path_samples;
      run.path_max_mm = std::fmax(run.path_max_mm, err_mm);
    }
    if (bound_wanted && t >= opt.settle_s - 1.0) {
      // Mṙ + (C + K) r = d with r, v_r, a_r of the true state (see the header).
      const JointVector e = ref.position - q, ed = ref.velocity - delta.velocity();
      const JointVector r = ed + wn * e, vr = ref.velocity + wn * e, ar = ref.acceleration + wn * ed;
      truth.mass_matrix(q, mt);
      truth.coriolis_matrix(q, delta.velocity(), ct);
      truth.gravity(q, gt);
      true_friction.torque(delta.velocity(), ft);
      JointVector world = JointVector::Zero(kJoints);
      for (int i = 0; i < kJoints; ++i) {
        if (applied.coupling_source[i] >= 0) world[i] = applied.coupling_gain[i] * delta.velocity()[applied.coupling_source[i]];
      }
      JointVector kr(kJoints);
      for (int i = 0; i < kJoints; ++i) kr[i] = passivity[i].k_nm_s * r[i];
      const JointVector d = mt * ar + ct * vr + gt + ft - world - (tau - kr);
      sup_d = std::fmax(sup_d, d.norm());
      const Eigen::SelfAdjointEigenSolver<control::Mat3> eig(mt.topLeftCorner<3, 3>());
      kappa = std::fmax(kappa, eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());
    }
    plant.cycle(opt.period_s, opt.substeps, tau);
    if (!delta.position().allFinite()) {
      run.finite = false;
      break;
    }
    if (opt.record && k % 10 == 0) {
      run.t_s.push_back(t);
      for (int i = 0; i < 3; ++i) {
        run.desired_m[i].push_back(p[i]);
        run.actual_m[i].push_back(actual[i]);
      }
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double& m : run.mse_rad2) m = run.finite ? m / static_cast<double>(cycles) : inf;
  run.path_rms_mm = run.finite && path_samples > 0 ? std::sqrt(path_sq / static_cast<double>(path_samples)) : inf;
  if (!run.finite) run.path_max_mm = run.max_error_settled_rad = inf;
  run.ultimate_bound_rad =
      bound_wanted ? std::sqrt(kappa) * sup_d / (k_min * wn) : std::numeric_limits<double>::quiet_NaN();
  return run;
}

}  // namespace motion::sim
