// A short excitation through the daemon's own cycle on a simulated two-link arm: every cycle
// is recorded, the group follows the Fourier series it was given (sampled by the cycle itself), and a fit of that very run
// gives back the arm it ran on (noise-free) — the whole path of motion-ident simulate.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include <Eigen/Cholesky>

#include "control/identification/identify.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/friction.hpp"
#include "control/identification/physical_parameters.hpp"
#include "control/io/urdf_loader.hpp"
#include "tools/motion-ident/cycle_run.hpp"
#include "tools/motion-ident/record_csv.hpp"

namespace motion::ident_tool {
namespace {

struct TwoLink {
  control::ChainModel truth = [] {
    const control::ChainModel file = control::load_urdf(MOTION_ROBOTS_DIR "/two_link.urdf");
    std::vector<control::ChainJointSpec> specs;
    for (Eigen::Index i = 0; i < file.dof(); ++i) {
      control::ChainJointSpec s = file.spec(i);
      s.link.mass_kg *= 1.3;
      s.friction.coulomb_nm = s.friction.static_nm = 0.5;
      s.friction.viscous_nm_s = 0.2;
      s.position_lower = -3.0;
      s.position_upper = 3.0;
      s.velocity_limit = 3.0;
      if (s.effort_limit <= 0.0) s.effort_limit = 100.0;
      specs.push_back(s);
    }
    return control::ChainModel("two_link_truth", specs, file.gravity());
  }();
  control::ChainModel nominal = control::load_urdf(MOTION_ROBOTS_DIR "/two_link.urdf");

  ident::FourierExcitation excitation() const {
    ident::FourierExcitation e;
    e.period_s = 3.0;
    e.a = Eigen::MatrixXd(2, 3);
    e.b = Eigen::MatrixXd(2, 3);
    e.a << 0.8, -0.4, 0.3, -0.5, 0.6, 0.2;
    e.b << 0.3, 0.5, -0.2, 0.4, -0.3, 0.6;
    e.offset_rad = control::JointVector::Constant(2, 0.2);
    e.make_rest_at_start();
    return e;
  }
};

TEST(CycleRun, RecordsEveryCycleAndFollowsTheExcitation) {
  const TwoLink arm;
  MachineSetup setup;
  setup.plant = &arm.truth;
  setup.model = &arm.nominal;
  setup.acceleration_limit_rad_s2 = control::JointVector::Constant(2, 20.0);
  const ident::FourierExcitation e = arm.excitation();
  const CycleRun run = run_on_cycle(setup, e, 2);
  ASSERT_GT(run.cycles.size(), 6000u);
  for (std::size_t k = 1; k < run.cycles.size(); ++k) ASSERT_EQ(run.cycles[k].cycle, run.cycles[k - 1].cycle + 1);
  // Computed torque on a model 30 % light, without friction. The error obeys
  // ë + 2ζωn ė + ωn² e = d, d = M̂⁻¹(τ_plant − τ_model) along the reference; with ζ = 1 no
  // frequency passes with a gain above 1/ωn², so rms(e) ≤ rms(d)/ωn² (Parseval, the motion being
  // periodic). A factor 1.2 leaves room for what that linear picture leaves out: the sampled
  // loop, the velocity filter's lag, d taken on the reference rather than on the motion. Most of
  // d is at the series' low harmonics, where the gain is close to 1/ωn², so the error is not far
  // below the bound either: a law handed the plant's own model would be.
  control::ChainDynamics plant(arm.truth), model(arm.nominal);
  control::JointFriction plant_friction;
  for (Eigen::Index i = 0; i < 2; ++i) plant_friction.joint[i] = arm.truth.spec(i).friction;
  Eigen::Vector2d d_sq = Eigen::Vector2d::Zero();
  const int samples = 3000;
  for (int k = 0; k < samples; ++k) {
    control::JointVector q, qd, qdd, tau_p, tau_m, f;
    e.sample(e.period_s * k / samples, q, qd, qdd);
    plant.inverse_dynamics(q, qd, qdd, tau_p);
    model.inverse_dynamics(q, qd, qdd, tau_m);
    plant_friction.torque(qd, f);
    control::JointMatrix m_hat;
    model.mass_matrix(q, m_hat);
    const Eigen::Vector2d d = m_hat.topLeftCorner(2, 2).ldlt().solve((tau_p + f - tau_m).head<2>());
    d_sq += d.cwiseAbs2();
  }
  const double wn = setup.gains.natural_frequency_rad_s;
  ASSERT_EQ(setup.gains.damping_ratio, 1.0);
  for (Eigen::Index i = 0; i < 2; ++i) {
    const double bound = std::sqrt(d_sq[i] / samples) / (wn * wn);
    const double e_rad = run.rms_error_rad[static_cast<std::size_t>(i)];
    std::printf("[ figure ] joint %d: rms tracking error %.2f mrad, linear bound rms(d)/wn^2 %.2f mrad\n",
                static_cast<int>(i), 1e3 * e_rad, 1e3 * bound);
    EXPECT_GT(e_rad, 0.5 * bound);
    EXPECT_LT(e_rad, 1.2 * bound);
  }
  // The reference joins the series at its start (the move's goal) and is the series from there.
  control::JointVector q, qd, qdd;
  e.sample(0.0, q, qd, qdd);
  bool at_start = false;
  for (const RecordedCycle& c : run.cycles) at_start = at_start || std::abs(c.ref[0] - q[0]) + std::abs(c.ref[1] - q[1]) < 1e-9;
  EXPECT_TRUE(at_start);
}

TEST(CycleRun, AFitOfTheRunGivesBackTheArm) {
  const TwoLink arm;
  MachineSetup setup;
  setup.plant = &arm.truth;
  setup.model = &arm.nominal;
  setup.acceleration_limit_rad_s2 = control::JointVector::Constant(2, 20.0);
  const CycleRun run = run_on_cycle(setup, arm.excitation(), 3);
  const std::string csv = (std::filesystem::temp_directory_path() / ("cycle_run_" + std::to_string(::getpid()) + ".csv")).string();
  write_recording_csv(csv, {arm.nominal.spec(0).name, arm.nominal.spec(1).name}, run.cycles);
  const ident::Recording rec = read_recording_csv(csv, {arm.nominal.spec(0).name, arm.nominal.spec(1).name});
  std::filesystem::remove(csv);
  ident::IdentifyOptions o;
  o.terms.offset = false;
  o.terms.armature = false;
  const ident::Identification id = ident::identify(arm.nominal, rec, o);
  const Eigen::VectorXd truth = id.base.from_full(ident::parameters_of(arm.truth, id.layout));
  for (Eigen::Index k = 0; k < id.base.size(); ++k) {
    EXPECT_NEAR(id.consistent.base[k], truth[k], 0.01 * std::abs(truth[k]) + 1e-3) << id.base.name(id.layout, k);
  }
}

}  // namespace
}  // namespace motion::ident_tool
