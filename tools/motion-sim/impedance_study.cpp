#include "tools/motion-sim/impedance_study.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "control/analysis/second_order_fit.hpp"
#include "control/environment/force_torque_sensor.hpp"
#include "control/environment/wrench.hpp"
#include "control/estimation/velocity_observer.hpp"
#include "control/io/delta3_loader.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/io/yaml_loader.hpp"
#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "control/laws/cartesian_impedance.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/contact_plant.hpp"
#include "control/plants/delta3_plant.hpp"

namespace motion::sim {
namespace {

using control::JointVector;
using control::TaskVector;
using control::Vec3;

// Timing and sensors.
constexpr double kPeriod = 1e-3;          // control period (s)
constexpr double kPlantStep = 1e-4;       // plant step inside a period (s)
constexpr double kEncoderCounts = 131072.0;
constexpr double kObserverBandwidth = 300.0;  // rad/s, ωo·T = 0.3

// The target impedance, from ωn and ζ. The UR5: translation M = 3 kg, K = 2000 N/m
// (ωn = 25.8 rad/s), rotation M = 0.05 kg m², K = 50 N m/rad (ωn = 31.6 rad/s). The delta gets
// the same translational ωn and the same inertia shaping: M is the share of its own task
// inertia along z at the start that the UR5's 3 kg is of the UR5's (kMassShare), K = M ωn².
// ζ = 0.7 on every axis.
constexpr double kMassT = 3.0, kStiffT = 2000.0, kMassR = 0.05, kStiffR = 50.0, kZeta = 0.7;
constexpr double kForceBandwidth = 2.0;  // rad/s: ωn/12.9, inside the rule ωf ≤ ωn/5

// The table and the tasks.
constexpr double kGap = 0.003;         // table below the tool at the start (m)
constexpr double kTableStiffness = 2e4;  // N/m
constexpr double kTableDamping = 50.0;   // N s/m
constexpr double kTableFriction = 0.3;
// A sensed force is fed back through M⁻¹ like the spring, so the regularised friction's viscous
// slope μF_n/v_s must stay inside the sampled loop's rule too: 0.3·20 N/(0.05 m/s)/3 kg·T = 0.04.
constexpr double kTableFrictionSpeed = 0.05;  // m/s
constexpr std::uint32_t kTareSamples = 100;
constexpr double kStep = 0.01;         // free-space step of x_ref along z (m)
constexpr double kDepth = 0.005;       // x_ref behind the surface (m)
constexpr double kForceTarget = 15.0;  // N, the UR5's; the delta's is kForceShare of its series-spring force
constexpr double kProbe = 0.1;         // tool length beyond the flange (m)

// Joint friction of the plant that the law's model leaves out.
constexpr double kViscous = 0.2, kCoulomb = 0.05;

const double kStartPose[6] = {0.0, -1.2, 1.6, -1.97, -std::numbers::pi / 2, 0.0};
// The delta: the platform at the centre of the report's circle, the sensor under it.
const Vec3 kDeltaStart(0.0, 0.0, -0.6);

Eigen::Isometry3d flange_in_wrist() {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();  // tool0 of ur5.urdf
  f.translation() = Vec3(0.0, 0.0823, 0.0);
  f.linear() = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  return f;
}

Eigen::Isometry3d tool_in_flange() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(0.0, 0.0, kProbe);
  return t;
}

control::SerialKinematicsConfig tool_kinematics() {
  control::SerialKinematicsConfig c;
  c.tool = flange_in_wrist() * tool_in_flange();
  c.task_dim = 6;
  return c;
}

/// The target per task axis: translation, then (where the task has them) rotation.
struct Target {
  double mass_t = kMassT, stiff_t = kStiffT, mass_r = kMassR, stiff_r = kStiffR;
  double force_n = kForceTarget;
  control::ImpedanceAxis translation() const { return {mass_t, 2.0 * kZeta * std::sqrt(stiff_t * mass_t), stiff_t}; }
};

control::ImpedanceConfig law_config(control::WrenchSource source, const JointVector& limits, const Target& t,
                                    Eigen::Index task_dim) {
  control::ImpedanceConfig c;
  for (Eigen::Index i = 0; i < task_dim; ++i) {
    const double m = i < 3 ? t.mass_t : t.mass_r, k = i < 3 ? t.stiff_t : t.stiff_r;
    c.axis[i] = {m, 2.0 * kZeta * std::sqrt(k * m), k};
  }
  c.period_s = kPeriod;
  c.wrench_source = source;
  c.torque_limit_nm = limits;
  c.force_bandwidth_rad_s = kForceBandwidth;
  return c;
}

control::ForceTorqueSensorParams sensor_params(std::uint64_t seed) {
  control::ForceTorqueSensorParams p;
  p.force_noise_n = Vec3::Constant(0.1);
  p.torque_noise_nm = Vec3::Constant(0.005);
  p.force_bias_n = Vec3(1.0, -0.6, 2.0);
  p.torque_bias_nm = Vec3(0.05, 0.02, -0.03);
  p.force_range_n = 500.0;
  p.torque_range_nm = 50.0;
  p.cutoff_hz = 200.0;
  p.seed = seed;
  return p;
}

/// The delta's sensor: a tenth of the UR5's in range, noise and bias (a small sensor for a
/// small robot), the same low-pass.
control::ForceTorqueSensorParams small_sensor_params(std::uint64_t seed) {
  control::ForceTorqueSensorParams p = sensor_params(seed);
  p.force_noise_n *= 0.1;
  p.torque_noise_nm *= 0.1;
  p.force_bias_n *= 0.1;
  p.torque_bias_nm *= 0.1;
  p.force_range_n *= 0.1;
  p.torque_range_nm *= 0.1;
  return p;
}

/// One robot as the study runs it: the law's model and kinematics, the observer's model, the
/// plant (the truth) with its tool kinematics, the start, the limits and the sensor.
struct Rig {
  std::string name;
  std::unique_ptr<control::DynamicsModel> law_model, observer_model;
  std::unique_ptr<control::Kinematics> law_kin;
  std::unique_ptr<control::Plant> plant;
  std::unique_ptr<control::Kinematics> plant_kin;
  JointVector q0, limits;
  Eigen::Isometry3d tool_in_sensor = Eigen::Isometry3d::Identity();
  control::ForceTorqueSensorParams sensor;
};

/// The UR5 (ur5.urdf the plant, ur5.yaml the law's model: the same numbers), a probe on the
/// flange pointing down; `friction`: joint friction the law does not know.
Rig ur5_rig(const ImpedanceStudyOptions& opt, bool friction) {
  Rig r;
  r.name = "ur5";
  const control::ChainModel law = control::load_chain_yaml(opt.robots_dir + "/ur5.yaml");
  r.law_model = std::make_unique<control::ChainDynamics>(law);
  r.observer_model = std::make_unique<control::ChainDynamics>(law);
  r.law_kin = std::make_unique<control::SerialKinematics>(law, tool_kinematics());
  const control::ChainModel truth = control::load_urdf(opt.robots_dir + "/ur5.urdf");
  const Eigen::Index n = truth.dof();
  r.limits.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) r.limits[i] = truth.spec(i).effort_limit;
  control::JointFriction f;
  if (friction) {
    for (Eigen::Index i = 0; i < n; ++i) f.joint[i] = {kCoulomb, kCoulomb, 0.1, kViscous, 0.01};
  }
  r.plant = std::make_unique<control::ChainPlant>(truth, f);
  r.plant_kin = std::make_unique<control::SerialKinematics>(truth, tool_kinematics());
  r.q0 = JointVector::Map(kStartPose, 6);
  r.tool_in_sensor = tool_in_flange();
  r.sensor = sensor_params(opt.seed);
  return r;
}

/// The delta-3 of delta3.yaml: the plant is model (b) by RK4, the law's model the same rigid
/// model; `friction`: the file's joint friction (the report's B), which the rigid model leaves
/// out, else none. The sensor sits at the platform.
Rig delta3_rig(const ImpedanceStudyOptions& opt, bool friction) {
  Rig r;
  r.name = "delta3";
  control::Delta3Robot robot = control::load_delta3_robot(opt.robots_dir + "/delta3.yaml");
  r.law_model = std::make_unique<control::Delta3RigidModel>(robot.geometry, robot.inertia);
  r.observer_model = std::make_unique<control::Delta3RigidModel>(robot.geometry, robot.inertia);
  r.law_kin = std::make_unique<control::Delta3Kinematics>(robot.geometry);
  r.plant_kin = std::make_unique<control::Delta3Kinematics>(robot.geometry);
  if (!friction) robot.joint_friction = control::FrictionParams{};
  r.plant = std::make_unique<control::Delta3Plant>(robot);
  r.limits = JointVector::Constant(3, robot.effort_limit_nm);
  control::TaskPose start;
  start.position_m = kDeltaStart;
  r.q0.resize(3);
  if (r.law_kin->inverse(start, JointVector::Zero(3), r.q0) != control::KinematicsStatus::kOk) {
    throw std::runtime_error("impedance study: the delta's start is out of reach");
  }
  r.sensor = small_sensor_params(opt.seed);
  return r;
}

/// Λ_zz at q: the mass the tool's z meets while the other task axes are held.
double task_inertia_z(control::DynamicsModel& model, control::Kinematics& kin, const JointVector& q) {
  control::JointMatrix m;
  control::TaskJacobian j;
  model.mass_matrix(q, m);
  kin.jacobian(q, j);
  const control::TaskMatrix inverse = j * m.llt().solve(j.transpose());
  return inverse.inverse()(2, 2);
}

double series_spring_force(double stiffness) { return stiffness * kTableStiffness * kDepth / (stiffness + kTableStiffness); }

/// The target for a rig: the UR5's as stated; another robot's from its own task inertia by the
/// share the UR5's M_d is of the UR5's (`mass_share`), and its force target by the UR5's ratio
/// of f_d to the series-spring force.
Target target_for(Rig& rig, double mass_share) {
  Target t;
  if (rig.name == "ur5") return t;
  const double omega = std::sqrt(kStiffT / kMassT);
  t.mass_t = mass_share * task_inertia_z(*rig.law_model, *rig.law_kin, rig.q0);
  t.stiff_t = t.mass_t * omega * omega;
  t.force_n = kForceTarget / series_spring_force(kStiffT) * series_spring_force(t.stiff_t);
  return t;
}

/// A robot on a table (or in free space) under the impedance law, one control period at a time.
class Bench {
 public:
  Bench(Rig rig, const Target& target, control::WrenchSource source, bool with_table)
      : rig_(std::move(rig)),
        target_(target),
        observer_(*rig_.observer_model, observer_config(), kPeriod),
        sensor_(rig_.sensor, kPeriod) {
    const Eigen::Index n = rig_.q0.size();
    law_ = std::make_unique<control::CartesianImpedance>(*rig_.law_kin, *rig_.law_model,
                                                         law_config(source, rig_.limits, target_, rig_.law_kin->task_dim()));
    q0_ = rig_.q0;
    control::TaskPose start;
    rig_.law_kin->forward(q0_, start);
    control::Environment env;
    if (with_table) {
      control::ContactPlaneParams table;
      table.point_m = start.position_m - Vec3(0.0, 0.0, kGap);
      table.normal = Vec3::UnitZ();
      table.stiffness_n_m = kTableStiffness;
      table.damping_n_s_m = kTableDamping;
      table.friction_coefficient = kTableFriction;
      table.friction_velocity_m_s = kTableFrictionSpeed;
      env.add(table);
      table_z_ = table.point_m.z();
    }
    plant_ = std::make_unique<control::ContactPlant>(std::move(rig_.plant), std::move(rig_.plant_kin), std::move(env),
                                                     kPlantStep);
    plant_->reset(q0_, JointVector::Zero(n));
    observer_.reset(q0_, JointVector::Zero(n));
    sensor_.reset(sensor_wrench());
    state_.position = q0_;
    state_.velocity = JointVector::Zero(n);
    law_->reset(state_);
    reference_.resize(rig_.law_kin->task_dim());
    reference_.pose = start;
    tau_.setZero(n);
    applied_.setZero(n);
    wrench_.setZero(rig_.law_kin->task_dim());
  }

  void cycle() {
    const double quantum = 2.0 * std::numbers::pi / kEncoderCounts;
    JointVector measured = plant_->position();
    for (Eigen::Index i = 0; i < measured.size(); ++i) measured[i] = quantum * std::round(measured[i] / quantum);
    if (cycles_ > 0) observer_.update(measured, applied_);
    state_.position = measured;
    state_.velocity = observer_.velocity();
    const control::ForceTorqueReading& reading = sensor_.sample(sensor_wrench());
    control::TaskPose pose;
    rig_.law_kin->forward(measured, pose);
    control::tool_wrench_from_sensor(reading.wrench, pose, rig_.tool_in_sensor, rig_.law_kin->task_dim(), wrench_);
    if (law_->update(reference_, wrench_, state_, kPeriod, tau_) == control::LawStatus::kNonFinite) {
      throw std::runtime_error("impedance study: the law produced a non-finite torque on " + rig_.name);
    }
    // What the observer's prediction should see: the drives' torque plus the sensed contact.
    control::TaskJacobian j;
    rig_.law_kin->jacobian(measured, j);
    applied_ = tau_;
    if (law_->config().wrench_source == control::WrenchSource::kMeasured) applied_.noalias() += j.transpose() * wrench_;
    plant_->step(kPeriod, tau_);
    ++cycles_;
  }

  double time_s() const { return static_cast<double>(cycles_) * kPeriod; }
  control::CartesianImpedance& law() { return *law_; }
  control::ContactPlant& plant() { return *plant_; }
  control::ForceTorqueSensor& sensor() { return sensor_; }
  control::TaskReference& reference() { return reference_; }
  const control::JointState& state() const { return state_; }
  const TaskVector& sensed_wrench() const { return wrench_; }
  const Target& target() const { return target_; }
  double table_z() const { return table_z_; }
  double tool_z() const { return plant_->tool_pose().position_m.z(); }
  /// The arm's own task inertia along z at the start (law's model).
  double task_inertia_z_at_start() { return task_inertia_z(*rig_.law_model, *rig_.law_kin, q0_); }

 private:
  static control::VelocityObserverConfig observer_config() {
    control::VelocityObserverConfig c;
    c.bandwidth_rad_s = kObserverBandwidth;
    return c;
  }
  control::Wrench sensor_wrench() const {
    const control::TaskPose& tool = plant_->tool_pose();
    Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();
    tool_pose.linear() = tool.rotation;
    tool_pose.translation() = tool.position_m;
    return control::wrench_in_frame(plant_->contact().force_n, tool.position_m, tool_pose * rig_.tool_in_sensor.inverse());
  }

  Rig rig_;
  Target target_;
  control::VelocityObserver observer_;
  control::ForceTorqueSensor sensor_;
  std::unique_ptr<control::CartesianImpedance> law_;
  std::unique_ptr<control::ContactPlant> plant_;
  control::TaskReference reference_;
  control::JointState state_;
  JointVector q0_, tau_, applied_;
  TaskVector wrench_;
  double table_z_ = 0.0;
  long cycles_ = 0;
};

/// Runs `seconds`, calling `each` after every cycle.
template <typename F>
void run_for(Bench& b, double seconds, F&& each) {
  const long cycles = std::lround(seconds / kPeriod);
  for (long k = 0; k < cycles; ++k) {
    b.cycle();
    each();
  }
}

/// Rests in free space for 0.1 s, then tares the sensor there over the next 0.1 s, as an
/// operator zeroes it before contact.
void settle_and_tare(Bench& b) {
  run_for(b, 0.1, [] {});
  b.sensor().tare(kTareSamples);
  run_for(b, 0.1, [] {});
}

/// Builds a robot's rig afresh for each run: `friction` says whether its plant has the joint
/// friction the law does not know.
using RigMaker = Rig (*)(const ImpedanceStudyOptions&, bool);

control::SecondOrderFit free_step(const ImpedanceStudyOptions& opt, RigMaker make, const Target& target,
                                  control::WrenchSource source, bool friction) {
  Bench b(make(opt, friction), target, source, false);
  settle_and_tare(b);
  const double z0 = b.tool_z();
  b.reference().pose.position_m.z() += kStep;
  std::vector<double> t, y;
  const double t0 = b.time_s();
  run_for(b, 1.5, [&] {
    t.push_back(b.time_s() - t0);
    y.push_back((b.tool_z() - z0) / kStep);
  });
  return control::fit_second_order_step(t.data(), y.data(), t.size());
}

struct Mean {
  double sum = 0.0;
  long count = 0;
  void add(double v) {
    sum += v;
    ++count;
  }
  double value() const { return count > 0 ? sum / static_cast<double>(count) : 0.0; }
};

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

struct ContactRun {
  double contact_force_n = 0.0, tracking_force_n = 0.0, overshoot = 0.0;
};

/// The table: x_ref ramped to kDepth behind it and held until 3 s, then the force loop to f_d
/// until 7 s. Records into `trace` when given.
ContactRun contact_run(const ImpedanceStudyOptions& opt, RigMaker make, const Target& target, bool friction,
                       ContactTrace* trace) {
  Bench b(make(opt, friction), target, control::WrenchSource::kMeasured, true);
  const auto record = [&] {
    if (trace == nullptr) return;
    trace->t_s.push_back(b.time_s());
    trace->force_n.push_back(b.plant().contact().force_n.z());
    trace->sensed_n.push_back(b.sensed_wrench()[2]);
    trace->target_n.push_back(b.law().telemetry().force_target_n[2]);
    trace->penetration_mm.push_back(1e3 * b.plant().contact().penetration_m);
  };
  settle_and_tare(b);
  const double z_start = b.reference().pose.position_m.z();
  const double z_goal = b.table_z() - kDepth;
  const double ramp_start = b.time_s();
  run_for(b, 0.5, [&] {
    const double s = std::min(1.0, (b.time_s() - ramp_start) / 0.5);
    b.reference().pose.position_m.z() = z_start + (z_goal - z_start) * s * s * (3.0 - 2.0 * s);
    record();
  });
  ContactRun out;
  Mean contact;
  const double hold_end = 3.0;
  run_for(b, hold_end - b.time_s(), [&] {
    if (b.time_s() > hold_end - 0.5) contact.add(b.plant().contact().force_n.z());
    record();
  });
  out.contact_force_n = contact.value();

  const double f_switch = b.plant().contact().force_n.z();
  const double f_d = b.target().force_n;
  const control::ForceTargetResult accepted = b.law().set_force_target(2, f_d, b.state().position);
  if (accepted.status != control::ImpedanceCheck::kOk) {
    throw std::runtime_error(std::string("impedance study: force target refused: ") + control::to_string(accepted.status));
  }
  double peak = f_switch;
  Mean tracking;
  const double track_end = 7.0;
  run_for(b, track_end - b.time_s(), [&] {
    peak = std::max(peak, b.plant().contact().force_n.z());
    if (b.time_s() > track_end - 0.5) tracking.add(b.plant().contact().force_n.z());
    record();
  });
  out.tracking_force_n = tracking.value();
  out.overshoot = (peak - f_d) / (f_d - f_switch);
  return out;
}

/// One robot's rows, figures and set-up lines.
RobotImpedanceStudy study_robot(const ImpedanceStudyOptions& opt, RigMaker make, double mass_share) {
  RobotImpedanceStudy r;
  Rig probe = make(opt, false);
  r.robot = probe.name;
  const Target target = target_for(probe, mass_share);
  const control::ImpedanceAxis z = target.translation();
  const double spring_force = series_spring_force(target.stiff_t);
  r.arm_task_inertia_kg = task_inertia_z(*probe.law_model, *probe.law_kin, probe.q0);

  for (bool friction : {false, true}) {
    std::vector<ImpedanceRow>& rows = friction ? r.friction_rows : r.rows;
    // Free space: a 1 cm step of x_ref along z, with the sensor (inertia shaping).
    const control::SecondOrderFit fit = free_step(opt, make, target, control::WrenchSource::kMeasured, friction);
    if (!fit.converged) throw std::runtime_error("impedance study: the free-step fit did not converge on " + r.robot);
    rows.push_back({r.robot, "free_step", "natural_frequency_rad_s", z.natural_frequency_rad_s(), fit.natural_frequency_rad_s});
    rows.push_back({r.robot, "free_step", "damping_ratio", z.damping_ratio(), fit.damping_ratio});
    const ContactRun c = contact_run(opt, make, target, friction, friction || !opt.record ? nullptr : &r.trace);
    rows.push_back({r.robot, "contact", "contact_force_n", spring_force, c.contact_force_n});
    rows.push_back({r.robot, "contact", "force_tracking_n", target.force_n, c.tracking_force_n});
    if (!friction) r.force_overshoot = c.overshoot;
  }
  r.arm_frequency_rad_s = std::sqrt(target.stiff_t / r.arm_task_inertia_kg);
  // The case that should lose: no sensor, so the apparent inertia is the arm's own.
  r.unmeasured_frequency_rad_s =
      free_step(opt, make, target, control::WrenchSource::kUnmeasured, false).natural_frequency_rad_s;
  r.contact_pole_times_period = std::sqrt((target.stiff_t + kTableStiffness) / target.mass_t) * kPeriod;
  r.target = {"M = " + num(target.mass_t) + " kg, K = " + num(target.stiff_t) + " N/m, zeta = " + num(kZeta) +
                  " (B = " + num(z.damping) + " N s/m) on x, y, z; rho*T = " +
                  num(control::fastest_pole_bound_rad_s(z) * kPeriod) + "; f_d = " + num(target.force_n) + " N",
              "its own task inertia along z at the start: Lambda_zz = " + num(r.arm_task_inertia_kg) + " kg"};
  return r;
}

}  // namespace

ImpedanceStudyResult run_impedance_study(const ImpedanceStudyOptions& opt) {
  ImpedanceStudyResult result;
  result.robots.push_back(study_robot(opt, ur5_rig, 0.0));
  // The delta's M_d takes the share of its own task inertia that the UR5's is of the UR5's.
  const double mass_share = kMassT / result.robots.front().arm_task_inertia_kg;
  result.robots.push_back(study_robot(opt, delta3_rig, mass_share));
  result.setup = {
      "ur5: plant ur5.urdf (RK4, " + num(kPlantStep * 1e3) +
          " ms steps); the law's model: ur5.yaml, the same numbers (the table's runs hand the law the exact model); a " +
          num(kProbe * 1e3) + " mm probe on the flange, pointing down; start q = [0, -1.2, 1.6, -1.97, -pi/2, 0] rad",
      "delta3: plant delta3.yaml, model (b) by RK4; the law's model: the same rigid model; the platform starts at (0, 0, " +
          num(kDeltaStart.z()) + ") m, the centre of the report's circle; the sensor at the platform",
      "friction runs: joint friction the law does not model: ur5 viscous " + num(kViscous) + " N m s/rad, Coulomb " +
          num(kCoulomb) + " N m per joint; delta3 the robot file's friction (the report's B)",
      "control: " + num(1.0 / kPeriod) + " Hz, 17-bit encoders, model-based velocity observer (" + num(kObserverBandwidth) +
          " rad/s)",
      "F/T sensor: ur5 noise sigma 0.1 N / 0.005 N m, bias [1, -0.6, 2] N, 500 N range; delta3 a tenth of each; 200 Hz "
      "low-pass, seed " + num(static_cast<double>(opt.seed)) + "; tared in free space over 0.1-0.2 s (mean of " +
          num(kTareSamples) + " readings)",
      "targets: zeta = " + num(kZeta) + "; ur5 M = " + num(kMassT) + " kg, K = " + num(kStiffT) +
          " N/m on x, y, z, M = " + num(kMassR) + " kg m^2, K = " + num(kStiffR) +
          " N m/rad on rotations; delta3 the same omega_n on x, y, z with M the UR5's share of its own Lambda_zz (" +
          num(mass_share) + "), and f_d the UR5's ratio to the series-spring force",
      "free_step: x_ref +" + num(kStep * 1e3) + " mm along z in free space at t = 0.2 s; fit of a second-order step over 1.5 s",
      "contact: table " + num(kGap * 1e3) + " mm below the tool, k_env = " + num(kTableStiffness) + " N/m, " +
          num(kTableDamping) + " N s/m, mu = " + num(kTableFriction) + " (regularised at " + num(kTableFrictionSpeed) +
          " m/s); x_ref ramped to " + num(kDepth * 1e3) +
          " mm behind it over 0.5 s, mean force over 2.5-3 s; then f_d (force loop " + num(kForceBandwidth) +
          " rad/s), mean over 6.5-7 s",
  };
  return result;
}

}  // namespace motion::sim
