#include "tools/motion-sim/tracking_study.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "control/estimation/velocity_observer.hpp"
#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/laws/pid.hpp"
#include "control/laws/robust_ctc.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/two_link_chain.hpp"
#include "control/plants/rigid_plant.hpp"
#include "control/trajectory/waypoint_path.hpp"
#include "tools/motion-sim/disturbed_plant.hpp"

namespace motion::sim {
namespace {

using control::JointVector;

constexpr int kJoints = 2;
constexpr double kTorqueLimit[kJoints] = {200.0, 60.0};
constexpr double kNaturalFrequency = 20.0;  // rad/s, shared by every law's design
constexpr double kEncoderCounts = 131072.0;
constexpr double kOffset = 0.05;  // initial position error (rad), as in the report's runs
// The class of model error the robust law is designed for: a constant torque bias up to 5 % of
// each joint's torque limit, and a joint 1 → 2 velocity coupling up to 5 N m s/rad.
constexpr double kBiasBoundFraction = 0.05;
constexpr double kCouplingBound = 5.0;

// A loop through five poses, 1.5 s per leg, repeated.
constexpr double kPoses[][kJoints] = {{0.0, 0.0}, {0.9, -0.8}, {0.3, 0.7}, {-0.5, 0.2}, {0.6, -0.3}};
constexpr int kPoseCount = 5;
constexpr double kLeg_s = 1.5;

control::JointLimits path_limits() {
  control::JointLimits l;
  l.velocity = JointVector::Constant(kJoints, 3.0);
  l.acceleration = JointVector::Constant(kJoints, 12.0);
  l.jerk = JointVector::Constant(kJoints, 150.0);
  return l;
}

void plan_path(control::WaypointPath& path, double duration) {
  const int legs = static_cast<int>(std::ceil(duration / kLeg_s));
  std::vector<JointVector> points;
  std::vector<double> times;
  for (int k = 0; k <= legs && k < control::kMaxWaypoints; ++k) {
    JointVector p(kJoints);
    p << kPoses[k % kPoseCount][0], kPoses[k % kPoseCount][1];
    points.push_back(p);
    times.push_back(k * kLeg_s);
  }
  if (path.plan(points.data(), times.data(), static_cast<int>(points.size()), path_limits()) !=
      control::PlanStatus::kOk) {
    throw std::invalid_argument("tracking: the study's path violates its own limits");
  }
}

struct Condition {
  control::TwoLinkParams plant;
  control::JointFriction friction;  // the plant's; no law models any
  Disturbance disturbance;
};

Condition make_condition(const std::string& name) {
  Condition c;
  c.disturbance.bias_nm = JointVector::Zero(kJoints);
  c.disturbance.noise_sigma_nm = JointVector::Zero(kJoints);
  c.disturbance.coupling_gain = JointVector::Zero(kJoints);
  if (name == "ideal") {
  } else if (name == "noise_bias") {
    c.disturbance.bias_nm << 6.0, 2.0;
    c.disturbance.noise_sigma_nm << 1.0, 0.3;
  } else if (name == "coupling") {
    c.disturbance.coupling_source[1] = 0;  // joint 1's velocity into joint 2: the modelled kind
    c.disturbance.coupling_gain[1] = 4.0;
  } else if (name == "unmodelled_coupling") {
    c.disturbance.coupling_source[0] = 1;  // the reverse: joint 2 into joint 1
    c.disturbance.coupling_gain[0] = 4.0;
  } else if (name == "bias_beyond_bound") {
    // Three times the robust law's class on both joints: still a constant bias (the adaptive
    // regressor has it), but beyond the ρ the robust law was given.
    for (int i = 0; i < kJoints; ++i) c.disturbance.bias_nm[i] = 3.0 * kBiasBoundFraction * kTorqueLimit[i];
  } else if (name == "payload") {
    c.plant.m2 += 2.0;  // the model still believes the nominal forearm
  } else if (name == "friction") {
    // Coulomb and viscous friction in the joints: a torque that flips with the velocity's sign,
    // which no constant bias, torque scale or coupling column can represent.
    c.friction.joint[0] = {6.0, 6.0, 0.1, 2.0, 0.01};
    c.friction.joint[1] = {2.0, 2.0, 0.1, 0.5, 0.01};
  } else {
    throw std::invalid_argument("tracking: unknown condition '" + name + "'");
  }
  return c;
}

}  // namespace

const UncertaintyClass& robust_uncertainty_class() {
  static const UncertaintyClass c = [] {
    UncertaintyClass u;
    double sum = 0.0;
    for (int i = 0; i < kJoints; ++i) {
      u.bias_max_nm.push_back(kBiasBoundFraction * kTorqueLimit[i]);
      sum += u.bias_max_nm.back() * u.bias_max_nm.back();
    }
    u.coupling_max_nm_s = kCouplingBound;
    u.rho = std::sqrt(sum + kCouplingBound * kCouplingBound);
    return u;
  }();
  return c;
}

std::string robust_uncertainty_description() {
  const UncertaintyClass& u = robust_uncertainty_class();
  std::ostringstream s;
  s << "robust_ctc designed for |bias_i| <= " << kBiasBoundFraction * 100.0 << " % of the torque limit (";
  for (std::size_t i = 0; i < u.bias_max_nm.size(); ++i) s << (i ? ", " : "") << u.bias_max_nm[i];
  s << " N m) and |coupling| <= " << u.coupling_max_nm_s << " N m s/rad: rho = ||(b_max, k_max)|| = " << u.rho;
  return s.str();
}

const std::vector<std::string>& tracking_laws() {
  static const std::vector<std::string> laws = {"pid", "ctc", "robust", "adaptive"};
  return laws;
}

const std::vector<std::string>& tracking_conditions() {
  static const std::vector<std::string> conditions = {"ideal", "noise_bias", "coupling", "bias_beyond_bound",
                                                      "unmodelled_coupling", "payload", "friction"};
  return conditions;
}

std::string tracking_trajectory_description() {
  return "waypoint path (piecewise quintic, control/trajectory/waypoint_path.hpp) looping through 5 poses, " +
         std::to_string(kLeg_s).substr(0, 3) + " s per leg; start " + std::to_string(kOffset).substr(0, 4) +
         " rad off the path";
}

std::string tracking_condition_description(const std::string& name) {
  if (name == "ideal") return "exact model";
  if (name == "noise_bias") return "torque bias [6, 2] N m (inside robust's class) + Gaussian noise sigma [1, 0.3] N m per cycle";
  if (name == "coupling") return "joint 2 receives 4 N m s/rad x qd1 (in both regressors, inside robust's class)";
  if (name == "bias_beyond_bound") return "torque bias [30, 9] N m: 3x robust's class (in both regressors)";
  if (name == "unmodelled_coupling") return "joint 1 receives 4 N m s/rad x qd2 (in no regressor)";
  if (name == "payload") return "forearm 2 kg heavier than the model (adaptive's torque scale covers part of it)";
  if (name == "friction") return "Coulomb [6, 2] N m + viscous [2, 0.5] N m s/rad in the joints (in no model or regressor)";
  throw std::invalid_argument("tracking: unknown condition '" + name + "'");
}

TrackingRun run_tracking(const std::string& law_name, const std::string& condition_name, const TrackingOptions& opt) {
  const Condition condition = make_condition(condition_name);
  control::TwoLinkArm plant_arm(condition.plant);
  control::RigidPlant rigid(plant_arm, condition.friction);
  DisturbedPlant plant(rigid, condition.disturbance, opt.seed);

  // Every law and the observer use the nominal model through the general chain code.
  control::ChainDynamics model(control::two_link_chain(control::TwoLinkParams{}));
  control::ChainDynamics observer_model(control::two_link_chain(control::TwoLinkParams{}));
  control::VelocityObserverConfig observer_config;
  observer_config.bandwidth_rad_s = 300.0;
  control::VelocityObserver observer(observer_model, observer_config, opt.period_s);

  control::WaypointPath path;
  plan_path(path, opt.duration_s);
  JointVector limit(kJoints);
  limit << kTorqueLimit[0], kTorqueLimit[1];

  // Inertia seen by each joint at the start, to express every law's gains at the same bandwidth.
  control::JointReference ref;
  path.sample(0.0, ref);
  control::JointMatrix m0;
  model.mass_matrix(ref.position, m0);
  const double wn = kNaturalFrequency;

  control::ExtendedRegressorConfig regressor_config;
  regressor_config.coupling_source[1] = 0;
  control::ExtendedRegressor regressor(model, regressor_config);
  // The robust law bounds torque-like uncertainty (bias, coupling) directly: a torque-scale column
  // would multiply its boundary-layer gain by τ₀² and make it chatter on encoder noise.
  control::ExtendedRegressorConfig robust_regressor_config = regressor_config;
  robust_regressor_config.torque_scale = false;
  control::ExtendedRegressor robust_regressor(model, robust_regressor_config);

  std::unique_ptr<control::Controller> law;
  const control::AdaptiveCtcController* adaptive = nullptr;
  if (law_name == "pid") {
    control::PidConfig c;
    c.torque_limit_nm = limit;
    for (int i = 0; i < kJoints; ++i) {
      const double m = m0(i, i);
      c.axis[i].kp = m * wn * wn;
      c.axis[i].kd = 2.0 * m * wn;
      c.axis[i].ki = 0.02 * m * wn * wn * wn;  // a slow integral, well below the PD corner
    }
    law = std::make_unique<control::PidController>(kJoints, c, &model);
  } else if (law_name == "ctc") {
    control::CtcConfig c;
    c.torque_limit_nm = limit;
    for (auto& a : c.axis) a = {wn, 1.0};
    law = std::make_unique<control::ComputedTorqueController>(model, c);
  } else if (law_name == "robust") {
    control::RobustCtcConfig c;
    c.torque_limit_nm = limit;
    for (int i = 0; i < kJoints; ++i) c.axis[i] = {wn, 2.0 * m0(i, i) * wn};
    c.rho = robust_uncertainty_class().rho;  // from the stated class, not from any condition's values
    c.epsilon = 0.5;  // rad/s of ‖Yᵀr‖: inside it the correction is a gain ρ/ε on r
    law = std::make_unique<control::RobustCtcController>(robust_regressor, c);
  } else if (law_name == "adaptive") {
    control::AdaptiveCtcConfig c;
    c.torque_limit_nm = limit;
    for (int i = 0; i < kJoints; ++i) c.axis[i] = {wn, 2.0 * m0(i, i) * wn};
    c.adaptation_gain.resize(regressor.parameters());
    c.adaptation_gain << 0.05, 0.05, 400.0, 100.0, 40.0;  // scale ×2, bias ×2, coupling
    auto a = std::make_unique<control::AdaptiveCtcController>(regressor, c);
    adaptive = a.get();
    law = std::move(a);
  } else {
    throw std::invalid_argument("tracking: unknown law '" + law_name + "'");
  }

  JointVector q0 = ref.position + JointVector::Constant(kJoints, kOffset);
  rigid.reset(q0, JointVector::Zero(kJoints));
  observer.reset(q0, JointVector::Zero(kJoints));
  law->reset(control::JointState{q0, JointVector::Zero(kJoints)});

  TrackingRun run;
  run.law = law_name;
  run.condition = condition_name;
  run.mse_rad2.assign(kJoints, 0.0);
  run.max_tau_nm.assign(kJoints, 0.0);
  run.max_tau_settled_nm.assign(kJoints, 0.0);
  if (opt.record) {
    run.reference.assign(kJoints, {});
    run.actual.assign(kJoints, {});
  }
  const long cycles = std::lround(opt.duration_s / opt.period_s);
  const double quantum = 2.0 * 3.141592653589793 / kEncoderCounts;
  control::JointState state;
  state.resize(kJoints);
  JointVector tau = JointVector::Zero(kJoints), measured(kJoints);
  for (long k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * opt.period_s;
    for (int i = 0; i < kJoints; ++i) measured[i] = quantum * std::round(rigid.position()[i] / quantum);
    if (k > 0) observer.update(measured, tau);
    state.position = measured;
    state.velocity = observer.velocity();
    path.sample(t, ref);
    if (law->update(ref, state, opt.period_s, tau) == control::LawStatus::kNonFinite) {
      run.finite = false;
      break;
    }
    for (int i = 0; i < kJoints; ++i) {
      const double e = ref.position[i] - rigid.position()[i];
      run.mse_rad2[i] += e * e;
      run.max_tau_nm[i] = std::max(run.max_tau_nm[i], std::abs(tau[i]));
      if (t >= 1.0) run.max_tau_settled_nm[i] = std::max(run.max_tau_settled_nm[i], std::abs(tau[i]));
    }
    plant.cycle(opt.period_s, opt.substeps, tau);
    if (!rigid.position().allFinite()) {
      run.finite = false;
      break;
    }
    if (opt.record && k % 10 == 0) {
      run.t_s.push_back(t);
      for (int i = 0; i < kJoints; ++i) {
        run.reference[i].push_back(ref.position[i]);
        run.actual[i].push_back(rigid.position()[i]);
      }
    }
  }
  for (double& m : run.mse_rad2) m = run.finite ? m / static_cast<double>(cycles) : std::numeric_limits<double>::infinity();
  if (adaptive != nullptr) {
    const auto& pi = adaptive->estimate();
    run.estimate.assign(pi.data(), pi.data() + pi.size());
  }
  return run;
}

}  // namespace motion::sim
