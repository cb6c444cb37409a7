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
#include "control/io/urdf_loader.hpp"
#include "control/io/yaml_loader.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "control/laws/cartesian_impedance.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/contact_plant.hpp"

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

// The target impedance, from ωn and ζ: translation M = 3 kg, K = 2000 N/m (ωn = 25.8 rad/s);
// rotation M = 0.05 kg m², K = 50 N m/rad (ωn = 31.6 rad/s); ζ = 0.7 on every axis.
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
constexpr double kForceTarget = 15.0;  // N
constexpr double kProbe = 0.1;         // tool length beyond the flange (m)

// Joint friction of the plant that the law's model leaves out.
constexpr double kViscous = 0.2, kCoulomb = 0.05;

const double kStartPose[6] = {0.0, -1.2, 1.6, -1.97, -std::numbers::pi / 2, 0.0};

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

control::ImpedanceConfig law_config(control::WrenchSource source, const JointVector& limits) {
  control::ImpedanceConfig c;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double m = i < 3 ? kMassT : kMassR, k = i < 3 ? kStiffT : kStiffR;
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

/// The UR5 on a table (or in free space) under the impedance law, one control period at a time.
class Bench {
 public:
  Bench(const ImpedanceStudyOptions& opt, control::WrenchSource source, bool with_table, bool with_friction)
      : law_model_(control::load_chain_yaml(opt.robots_dir + "/ur5.yaml")),
        observer_model_(law_model_.model()),
        law_kin_(law_model_.model(), tool_kinematics()),
        observer_(observer_model_, observer_config(), kPeriod),
        sensor_(sensor_params(opt.seed), kPeriod) {
    const control::ChainModel truth = control::load_urdf(opt.robots_dir + "/ur5.urdf");
    const Eigen::Index n = truth.dof();
    JointVector limits(n);
    for (Eigen::Index i = 0; i < n; ++i) limits[i] = truth.spec(i).effort_limit;
    law_ = std::make_unique<control::CartesianImpedance>(law_kin_, law_model_, law_config(source, limits));
    control::JointFriction friction;
    if (with_friction) {
      for (Eigen::Index i = 0; i < n; ++i) friction.joint[i] = {kCoulomb, kCoulomb, 0.1, kViscous, 0.01};
    }
    q0_ = JointVector::Map(kStartPose, 6);
    control::TaskPose start;
    law_kin_.forward(q0_, start);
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
    plant_ = std::make_unique<control::ContactPlant>(std::make_unique<control::ChainPlant>(truth, friction),
                                                     std::make_unique<control::SerialKinematics>(truth, tool_kinematics()),
                                                     std::move(env), kPlantStep);
    plant_->reset(q0_, JointVector::Zero(n));
    observer_.reset(q0_, JointVector::Zero(n));
    sensor_.reset(sensor_wrench());
    state_.position = q0_;
    state_.velocity = JointVector::Zero(n);
    law_->reset(state_);
    reference_.resize(6);
    reference_.pose = start;
    tau_.setZero(n);
    applied_.setZero(n);
    wrench_.setZero(6);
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
    law_kin_.forward(measured, pose);
    control::tool_wrench_from_sensor(reading.wrench, pose, tool_in_flange(), 6, wrench_);
    if (law_->update(reference_, wrench_, state_, kPeriod, tau_) == control::LawStatus::kNonFinite) {
      throw std::runtime_error("impedance study: the law produced a non-finite torque");
    }
    // What the observer's prediction should see: the drives' torque plus the sensed contact.
    control::TaskJacobian j;
    law_kin_.jacobian(measured, j);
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
  double table_z() const { return table_z_; }
  double tool_z() const { return plant_->tool_pose().position_m.z(); }
  /// The arm's own task inertia along z at the start (law's model): Λ_zz, the mass z meets
  /// while the other task axes are held.
  double task_inertia_z() {
    control::JointMatrix m;
    control::TaskJacobian j;
    law_model_.mass_matrix(q0_, m);
    law_kin_.jacobian(q0_, j);
    const control::TaskMatrix inverse = j * m.llt().solve(j.transpose());
    return inverse.inverse()(2, 2);
  }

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
    return control::wrench_in_frame(plant_->contact().force_n, tool.position_m, tool_pose * tool_in_flange().inverse());
  }

  control::ChainDynamics law_model_;
  control::ChainDynamics observer_model_;
  control::SerialKinematics law_kin_;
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

control::SecondOrderFit free_step(const ImpedanceStudyOptions& opt, control::WrenchSource source, bool friction) {
  Bench b(opt, source, false, friction);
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
ContactRun contact_run(const ImpedanceStudyOptions& opt, bool friction, ContactTrace* trace, double* lambda_zz) {
  Bench b(opt, control::WrenchSource::kMeasured, true, friction);
  if (lambda_zz != nullptr) *lambda_zz = b.task_inertia_z();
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
  const control::ForceTargetResult accepted = b.law().set_force_target(2, kForceTarget, b.state().position);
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
  out.overshoot = (peak - kForceTarget) / (kForceTarget - f_switch);
  return out;
}

}  // namespace

ImpedanceStudyResult run_ur5_impedance_study(const ImpedanceStudyOptions& opt) {
  ImpedanceStudyResult r;
  const control::ImpedanceAxis z{kMassT, 2.0 * kZeta * std::sqrt(kStiffT * kMassT), kStiffT};
  const double spring_force = kStiffT * kTableStiffness * kDepth / (kStiffT + kTableStiffness);

  for (bool friction : {false, true}) {
    std::vector<ImpedanceRow>& rows = friction ? r.friction_rows : r.rows;
    // Free space: a 1 cm step of x_ref along z, with the sensor (inertia shaping).
    const control::SecondOrderFit fit = free_step(opt, control::WrenchSource::kMeasured, friction);
    if (!fit.converged) throw std::runtime_error("impedance study: the free-step fit did not converge");
    rows.push_back({"ur5", "free_step", "natural_frequency_rad_s", z.natural_frequency_rad_s(), fit.natural_frequency_rad_s});
    rows.push_back({"ur5", "free_step", "damping_ratio", z.damping_ratio(), fit.damping_ratio});
    double lambda_zz = 0.0;
    const ContactRun c = contact_run(opt, friction, friction || !opt.record ? nullptr : &r.trace, &lambda_zz);
    rows.push_back({"ur5", "contact", "contact_force_n", spring_force, c.contact_force_n});
    rows.push_back({"ur5", "contact", "force_tracking_n", kForceTarget, c.tracking_force_n});
    if (!friction) {
      r.force_overshoot = c.overshoot;
      r.arm_frequency_rad_s = std::sqrt(kStiffT / lambda_zz);
    }
  }
  // The case that should lose: no sensor, so the apparent inertia is the arm's own.
  r.unmeasured_frequency_rad_s = free_step(opt, control::WrenchSource::kUnmeasured, false).natural_frequency_rad_s;
  r.contact_pole_times_period = std::sqrt((kStiffT + kTableStiffness) / kMassT) * kPeriod;

  r.setup = {
      "plant: ur5.urdf (RK4, " + num(kPlantStep * 1e3) +
          " ms steps); the law's model: ur5.yaml, the same numbers (the table's runs hand the law the exact model)",
      "friction runs: the plant has joint friction the law does not model (viscous " + num(kViscous) +
          " N m s/rad, Coulomb " + num(kCoulomb) + " N m per joint)",
      "tool: a " + num(kProbe * 1e3) + " mm probe on the flange, pointing down; start pose q = [0, -1.2, 1.6, -1.97, -pi/2, 0] rad",
      "control: " + num(1.0 / kPeriod) + " Hz, 17-bit encoders, model-based velocity observer (" + num(kObserverBandwidth) +
          " rad/s)",
      "F/T sensor at the flange: noise sigma 0.1 N / 0.005 N m, bias [1, -0.6, 2] N, 200 Hz low-pass, 500 N range, seed " +
          num(static_cast<double>(opt.seed)) + "; tared in free space over 0.1-0.2 s (mean of " + num(kTareSamples) + " readings)",
      "target: M = " + num(kMassT) + " kg, K = " + num(kStiffT) + " N/m, zeta = " + num(kZeta) + " (B = " + num(z.damping) +
          " N s/m) on x, y, z; M = " + num(kMassR) + " kg m^2, K = " + num(kStiffR) + " N m/rad on rotations; rho*T = " +
          num(control::fastest_pole_bound_rad_s(z) * kPeriod),
      "free_step: x_ref +" + num(kStep * 1e3) + " mm along z in free space at t = 0.2 s; fit of a second-order step over 1.5 s",
      "contact: table " + num(kGap * 1e3) + " mm below the tool, k_env = " + num(kTableStiffness) + " N/m, " +
          num(kTableDamping) + " N s/m, mu = " + num(kTableFriction) + " (regularised at " + num(kTableFrictionSpeed) +
          " m/s); x_ref ramped to " + num(kDepth * 1e3) +
          " mm behind it over 0.5 s, mean force over 2.5-3 s; then f_d = " + num(kForceTarget) +
          " N (force loop " + num(kForceBandwidth) + " rad/s), mean over 6.5-7 s",
  };
  return r;
}

}  // namespace motion::sim
