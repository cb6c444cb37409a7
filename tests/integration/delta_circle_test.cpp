// config/examples/delta_circle.yaml through motiond's own cycle on simulated time: the delta-3
// on the simulated bus traces the report's circle under computed torque, and the tool point
// (forward kinematics of the measured joints, as every sample carries it) stays within the bound
// the gains give, all the way round.
//
// The bound. The law's model is the plant's rigid model (b); what it does not know is the axes'
// friction τ_f (no friction_feedforward). Computed torque then leaves each joint with
//   ë + 2ζωn ė + ωn² e = (M⁻¹ τ_f)ᵢ,
// and for ζ = 1 the impulse response t·e^(−ωn t) is positive with integral 1/ωn², so from rest
// |eᵢ| ≤ sup |(M⁻¹ τ_f)ᵢ| / ωn². The tool point is off the path by at most ‖J‖₂ ‖e‖₂ ≤
// ‖J‖₂ √3 maxᵢ |eᵢ|. Both suprema are taken along the reference circle (τ_f = B q̇_ref, M and J
// of model (b) there). What the rule leaves out — the 1 ms sampling and hold, the velocity
// estimate's filter, friction at the measured rather than the reference speed — is covered by a
// factor 2, and the encoder's quantum q₀ adds ‖J‖₂ √3 q₀.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "config/loader.hpp"
#include "control/io/delta3_loader.hpp"
#include "control/kinematics/delta3_kinematics.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "daemon/cycle/cartesian_path.hpp"
#include "rt/clock.hpp"
#include "tests/integration/scripted_task.hpp"

namespace motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kUnmodelledFactor = 2.0;
constexpr std::uint64_t kCycles = 10'000;  // 10 s: approach, dwell, one revolution and the start of the next

std::string example() { return std::string(MOTION_EXAMPLES_DIR) + "/delta_circle.yaml"; }

daemon::CircleParams circle_of(const config::CircleConfig& c) {
  daemon::CircleParams p;
  p.enabled = true;
  for (std::size_t k = 0; k < 3; ++k) {
    p.centre_m[k] = c.centre_m[k];
    p.normal[k] = c.normal[k];
    p.start_direction[k] = c.start_direction[k];
  }
  p.radius_m = c.radius_m;
  p.duration_s = c.duration_s;
  return p;
}

struct Bound {
  double joint_rad = 0.0;  ///< sup |eᵢ| by the rule
  double tcp_m = 0.0;      ///< what the run is held to
};

/// The rule of the header, along the reference circle.
Bound derive_bound(const config::Config& cfg, const control::Delta3Robot& robot) {
  const double wn = cfg.groups[0].ctc.gains[0].natural_frequency_rad_s;
  for (const auto& g : cfg.groups[0].ctc.gains) {
    EXPECT_EQ(g.natural_frequency_rad_s, wn);
    EXPECT_EQ(g.damping_ratio, 1.0);  // the positive impulse response the rule needs
  }
  EXPECT_FALSE(cfg.groups[0].friction_feedforward);
  control::Delta3Kinematics kin(robot.geometry);
  control::Delta3RigidModel model(robot.geometry, robot.inertia);
  control::CartesianCurve curve = control::CartesianCurve::line(control::Vec3::Zero(), control::Vec3::Zero());
  control::ArcTimeLaw law;
  daemon::make_circle(circle_of(cfg.program.circle), curve, law);
  control::CartesianTrajectory circle(kin, curve, law);
  control::Vec3 start_theta;
  EXPECT_EQ(kin.inverse_position(curve.at(0.0).position_m, start_theta), control::KinematicsStatus::kOk);
  control::JointVector seed(3);
  seed = start_theta;
  EXPECT_EQ(circle.check(seed).status, control::KinematicsStatus::kOk);

  double sup_d = 0.0, sup_j = 0.0;
  control::JointReference ref;
  ref.resize(3);
  control::JointMatrix m;
  control::TaskJacobian j;
  for (double t = 0.0; t <= law.duration(); t += 1e-3) {
    EXPECT_EQ(circle.sample(t, ref), control::KinematicsStatus::kOk);
    model.mass_matrix(ref.position, m);
    control::Vec3 tau_f;
    for (int i = 0; i < 3; ++i) tau_f[i] = cfg.axes[static_cast<std::size_t>(i)].friction.viscous_nm_s * ref.velocity[i];
    const control::Vec3 d = m.topLeftCorner<3, 3>().inverse() * tau_f;
    sup_d = std::fmax(sup_d, d.cwiseAbs().maxCoeff());
    EXPECT_EQ(kin.jacobian(ref.position, j), control::KinematicsStatus::kOk);
    sup_j = std::fmax(sup_j, Eigen::JacobiSVD<Eigen::Matrix3d>(j.topLeftCorner<3, 3>()).singularValues()[0]);
  }
  Bound b;
  b.joint_rad = sup_d / (wn * wn);
  const double quantum = 2.0 * kPi / cfg.axes[0].encoder_counts_per_rev;
  b.tcp_m = sup_j * std::sqrt(3.0) * (kUnmodelledFactor * b.joint_rad + quantum);
  return b;
}

TEST(DeltaCircle, TheToolPointTracesTheWholeCircleWithinTheBoundOfItsGains) {
  const config::Config cfg = config::load_file(example(), daemon::config_checks());
  ASSERT_EQ(cfg.buses[0].plant, config::PlantKind::kDelta3);
  ASSERT_EQ(cfg.groups[0].law, config::LawKind::kCtc);
  const control::Delta3Robot robot = daemon::load_delta3(cfg, cfg.buses[0]);
  const Bound bound = derive_bound(cfg, robot);
  ASSERT_GT(bound.tcp_m, 0.0);
  ASSERT_LT(bound.tcp_m, 0.1 * cfg.program.circle.radius_m);  // a bound that says something

  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  test::ScriptedTask task(*cycle);
  task.last_cycle = kCycles;
  task.samples.reserve(kCycles + 10);
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, 0.0), task);
  loop.run();
  cycle->deactivate();

  for (const auto& e : task.events) {
    EXPECT_NE(e.severity, rt::Severity::kFault) << rt::event_name(e.code) << " at cycle " << e.cycle << " axis " << e.axis;
  }
  const control::Vec3 c(cfg.program.circle.centre_m[0], cfg.program.circle.centre_m[1], cfg.program.circle.centre_m[2]);
  const control::Vec3 n = control::Vec3(cfg.program.circle.normal[0], cfg.program.circle.normal[1],
                                        cfg.program.circle.normal[2]).normalized();
  const control::Vec3 e1 = control::Vec3(cfg.program.circle.start_direction[0], cfg.program.circle.start_direction[1],
                                         cfg.program.circle.start_direction[2]).normalized();
  const control::Vec3 e2 = n.cross(e1);
  const double r = cfg.program.circle.radius_m;

  control::Delta3Kinematics fk(robot.geometry);  // a second instance: the samples' TCP is FK of their joints
  double worst = 0.0, angle = 0.0, previous = 0.0, swept = 0.0;
  bool first = true, seen[36] = {};
  int on_circle = 0;
  for (const auto& s : task.samples) {
    if (s.source != daemon::MotionSource::kCartesian) {
      if (on_circle > 0) break;  // the first revolution is over
      continue;
    }
    ++on_circle;
    ASSERT_TRUE(s.tcp_valid) << "cycle " << s.cycle;
    control::Vec3 p_fk;
    ASSERT_EQ(fk.forward_position(control::Vec3(s.position_rad[0], s.position_rad[1], s.position_rad[2]), p_fk),
              control::KinematicsStatus::kOk);
    const control::Vec3 p(s.tcp_m[0], s.tcp_m[1], s.tcp_m[2]);
    EXPECT_LT((p - p_fk).norm(), 1e-12) << "cycle " << s.cycle;
    const control::Vec3 rel = p - c;
    const double h = rel.dot(n);
    const double rho = (rel - h * n).norm();
    worst = std::fmax(worst, std::hypot(rho - r, h));
    const double phi = std::atan2(rel.dot(e2), rel.dot(e1));
    if (first) {
      previous = phi;
      first = false;
    }
    double step = phi - previous;
    step -= 2.0 * kPi * std::round(step / (2.0 * kPi));
    angle += step;
    swept = std::fmax(swept, angle);
    previous = phi;
    seen[static_cast<int>(std::floor((phi + kPi) / (2.0 * kPi) * 36.0)) % 36] = true;
  }
  const double revolution_cycles = cfg.program.circle.duration_s / (static_cast<double>(cfg.rt.period_us) * 1e-6);
  EXPECT_GT(on_circle, static_cast<int>(revolution_cycles) - 2) << "the run saw the whole revolution";
  EXPECT_LT(worst, bound.tcp_m) << "rule: " << bound.joint_rad << " rad per joint";
  EXPECT_GT(worst, 0.0);
  // Round the whole circle, right-handed about the normal, every 10° sector visited.
  EXPECT_GT(swept, 2.0 * kPi - 2.0 * bound.tcp_m / r);
  for (int k = 0; k < 36; ++k) EXPECT_TRUE(seen[k]) << "sector " << k;
  std::printf("delta circle: worst distance %.3g mm, bound %.3g mm (rule %.3g rad per joint), swept %.4f rad\n",
              worst * 1e3, bound.tcp_m * 1e3, bound.joint_rad, swept);
}

}  // namespace
}  // namespace motion
