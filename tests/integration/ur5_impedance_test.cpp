// config/examples/ur5_impedance.yaml through motiond's own cycle on simulated time: the UR5-like
// arm rests on the table under Cartesian impedance, for three minutes without a fault.
//
// At rest the tool's spring K_d and the table's k_env are in series: with x_ref a depth δ behind
// the surface (along its normal) the contact force is F = K_d k_env δ / (K_d + k_env). With the
// sensor the law cancels the measured wrench, so that holds exactly when the measurement is the
// truth and the model is the plant's (the example's: the same robot file, no Coulomb friction in
// the joints). What is left at rest, and the tolerance it gives:
//   - the encoders: each joint is read within one quantum q₀ of the truth, so the tool point the
//     law sees is off by at most ‖J‖₂ √n q₀, which the spring K_d turns into a force;
//   - the tare: the sensor's zero is the mean of N filtered readings; its error is about σ/√N
//     per component (σ the noise), taken at three standard deviations, and it reaches the
//     contact force once through the spring and once through the inertia shaping (M_d Λ⁻¹),
//     bounded by 1 + M_d / λ_min(Λ) on the translation rows.
// The force loop then settles the measured force at f_d, so its steady force is held to the tare
// term alone, and its overshoot beyond f_d to 20 % of the step (the bound). The sensor's
// noise is seeded: a run repeats to the bit, another seed gives another run.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "config/loader.hpp"
#include "control/kinematics/serial_kinematics.hpp"
#include "control/models/chain_dynamics.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "drivers/sim/sim_bus.hpp"
#include "rt/clock.hpp"
#include "rt/sanitizer.hpp"
#include "tests/integration/scripted_task.hpp"

namespace motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 1e-3;
// Under a sanitizer the arm's dynamics run some twenty times slower, so the phases shrink to
// what their steady states need (the claim of minutes is the plain build's).
constexpr bool kSanitized = MOTION_ASAN || MOTION_TSAN;
constexpr std::uint64_t kForceOnCycle = kSanitized ? 10'000 : 20'000;    // the rest force over its last 5 s
constexpr std::uint64_t kForceOffCycle = kSanitized ? 25'000 : 120'000;  // the force target held until then
constexpr std::uint64_t kCycles = kSanitized ? 35'000 : 180'000;         // three minutes
constexpr double kForceTarget = 15.0;              // N, above the rest force: the loop presses harder
constexpr double kAverage_s = 5.0;                 // the last seconds of each phase are its steady state

std::string example() { return std::string(MOTION_EXAMPLES_DIR) + "/ur5_impedance.yaml"; }

/// The truth of every cycle (the simulated contact) and the commands of the script.
class ContactTask final : public rt::CycleTask {
 public:
  ContactTask(daemon::MotionCycle& cycle, const drivers::SimBus& bus) : cycle_(cycle), bus_(bus) {
    force_n.reserve(kCycles + 10);
  }
  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept override {
    if (t.cycle == kForceOnCycle) {
      daemon::GroupCommand c;
      c.type = daemon::GroupCommand::Type::kForceTarget;
      c.sequence = 1;
      c.task_axis = 2;
      c.force_n = kForceTarget;
      cycle_.commands().try_push(c);
    }
    if (t.cycle == kForceOffCycle) {
      daemon::GroupCommand c;
      c.type = daemon::GroupCommand::Type::kForceClear;
      c.sequence = 2;
      c.task_axis = 2;
      cycle_.commands().try_push(c);
    }
    const bool more = cycle_.run_cycle(t, phases);
    force_n.push_back(bus_.contact()->force_n.z());
    daemon::CycleSample s;
    while (cycle_.samples().try_pop(s)) {
      last = s;
      if (s.impedance && !std::isnan(s.force_target_n[2])) target_seen = s.force_target_n[2];
    }
    rt::Event e;
    while (cycle_.events().pop(e)) {
      if (e.severity == rt::Severity::kFault || e.code == rt::EventCode::kCommandRejected) events.push_back(e);
    }
    return more && t.cycle < kCycles;
  }
  std::vector<double> force_n;
  std::vector<rt::Event> events;
  daemon::CycleSample last;
  double target_seen = 0.0;

 private:
  daemon::MotionCycle& cycle_;
  const drivers::SimBus& bus_;
};

double mean_before(const std::vector<double>& v, std::uint64_t end_cycle) {
  const auto n = static_cast<std::size_t>(kAverage_s / kPeriod);
  double sum = 0.0;
  for (std::size_t k = end_cycle - n; k < end_cycle; ++k) sum += v[k];
  return sum / static_cast<double>(n);
}

struct Expected {
  double rest_force_n = 0.0;
  double rest_tolerance_n = 0.0;
  double tare_tolerance_n = 0.0;
};

/// The closed form and its tolerance (the header's rule), from the example's own numbers.
Expected expected(const config::Config& cfg) {
  const config::BusConfig& bus = cfg.buses[0];
  const config::ContactPlaneConfig& table = bus.environment.planes[0];
  const config::ForceSensorConfig& sensor = bus.environment.sensor;
  const config::ImpedanceAxisConfig& z = cfg.groups[0].impedance.axes[2];
  EXPECT_EQ(table.normal, (std::vector<double>{0.0, 0.0, 1.0}));  // the z axis is the normal
  for (const auto& a : cfg.axes) EXPECT_EQ(a.friction.coulomb_nm, 0.0) << a.name;

  const control::ChainModel robot = daemon::load_robot(cfg, bus);
  control::SerialKinematicsConfig kc;
  kc.task_dim = 6;
  control::SerialKinematics kin(robot, kc);
  control::ChainDynamics model(robot);
  const auto n = static_cast<Eigen::Index>(cfg.axes.size());
  control::JointVector press(n);
  for (Eigen::Index i = 0; i < n; ++i) press[i] = cfg.program.waypoints.back()[static_cast<std::size_t>(i)];
  control::TaskPose x_ref;
  EXPECT_EQ(kin.forward(press, x_ref), control::KinematicsStatus::kOk);
  const double depth = table.point_m[2] - x_ref.position_m.z();
  EXPECT_GT(depth, 0.0);

  Expected e;
  const double k_env = table.stiffness_n_m;
  e.rest_force_n = z.stiffness * k_env * depth / (z.stiffness + k_env);

  control::TaskJacobian j;
  EXPECT_EQ(kin.jacobian(press, j), control::KinematicsStatus::kOk);
  const double j_norm = Eigen::JacobiSVD<Eigen::MatrixXd>(j.topRows(3)).singularValues()[0];
  const double quantum = 2.0 * kPi / cfg.axes[0].encoder_counts_per_rev;
  const double encoder_n = z.stiffness * j_norm * std::sqrt(static_cast<double>(n)) * quantum;

  control::JointMatrix m;
  model.mass_matrix(press, m);
  const Eigen::MatrixXd lambda = (j * m.llt().solve(j.transpose())).inverse();
  const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lambda.topLeftCorner(3, 3)).eigenvalues()[0];
  const double sigma = *std::max_element(sensor.force_noise_n.begin(), sensor.force_noise_n.end());
  e.tare_tolerance_n = 3.0 * sigma / std::sqrt(static_cast<double>(sensor.tare_samples)) * (1.0 + z.inertia / lambda_min);
  e.rest_tolerance_n = encoder_n + e.tare_tolerance_n;
  return e;
}

TEST(Ur5Impedance, RestsOnTheTableWithTheSeriesSpringForceThenReachesTheForceTargetForMinutes) {
  const config::Config cfg = config::load_file(example(), daemon::config_checks());
  ASSERT_EQ(cfg.groups[0].law, config::LawKind::kImpedance);
  ASSERT_EQ(cfg.rt.period_us, 1000);
  const Expected want = expected(cfg);
  ASSERT_GT(want.rest_force_n, 1.0);
  ASSERT_LT(want.rest_tolerance_n, 0.05 * want.rest_force_n);  // a tolerance that says something

  auto cycle = daemon::build_motion_cycle(cfg);
  auto* bus = dynamic_cast<drivers::SimBus*>(&cycle->bus(0));
  ASSERT_NE(bus, nullptr);
  ASSERT_NE(bus->contact(), nullptr);
  cycle->activate();
  ContactTask task(*cycle, *bus);
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, 0.0), task);
  loop.run();
  cycle->deactivate();

  for (const auto& e : task.events) {
    ADD_FAILURE() << rt::event_name(e.code) << " at cycle " << e.cycle << " axis " << e.axis << " value " << e.value
                  << " limit " << e.limit;
  }
  ASSERT_EQ(task.force_n.size(), kCycles + 1);
  EXPECT_EQ(task.last.state, daemon::GroupState::kEnabled);
  EXPECT_TRUE(task.last.impedance);
  EXPECT_EQ(task.target_seen, kForceTarget);
  EXPECT_TRUE(std::isnan(task.last.force_target_n[2]));  // cleared

  const double rest = mean_before(task.force_n, kForceOnCycle);
  EXPECT_NEAR(rest, want.rest_force_n, want.rest_tolerance_n);

  double peak = 0.0;
  for (std::uint64_t k = kForceOnCycle; k < kForceOffCycle; ++k) peak = std::max(peak, task.force_n[k]);
  const double tracked = mean_before(task.force_n, kForceOffCycle);
  EXPECT_NEAR(tracked, kForceTarget, want.tare_tolerance_n);
  EXPECT_LE(peak - kForceTarget, 0.2 * (kForceTarget - rest)) << "peak " << peak;

  // Cleared, the reference returns and the rest force with it.
  EXPECT_NEAR(mean_before(task.force_n, kCycles), want.rest_force_n, want.rest_tolerance_n);
  std::printf("rest %.4f N (closed form %.4f +- %.4f), tracked %.4f N, peak %.4f N, after clear %.4f N\n", rest,
              want.rest_force_n, want.rest_tolerance_n, tracked, peak, mean_before(task.force_n, kCycles));
}

/// The sensed fz of the first `cycles` cycles of the example, `from` replaced by `to` in its text.
std::vector<double> sensed_fz(std::uint64_t cycles, const std::string& from = "", const std::string& to = "") {
  std::ifstream in(example());
  std::ostringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  if (!from.empty()) yaml.replace(yaml.find(from), from.size(), to);
  const config::Config cfg = config::load_string(yaml, example(), daemon::config_checks());
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  test::ScriptedTask task(*cycle);
  task.last_cycle = cycles;
  task.samples.reserve(cycles + 10);
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, 0.0), task);
  loop.run();
  cycle->deactivate();
  std::vector<double> out;
  for (const auto& sample : task.samples) out.push_back(sample.wrench[2]);
  return out;
}

TEST(Ur5Impedance, TheSensorsNoiseIsSeeded) {
  // Pressing on the table from about 2.5 s: 4 s take in the contact.
  const std::vector<double> a = sensed_fz(4000), b = sensed_fz(4000);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);  // the same seed, the same run to the bit
  EXPECT_GT(a.back(), 1.0);
  const std::vector<double> c = sensed_fz(4000, "seed: 7", "seed: 8");
  ASSERT_EQ(c.size(), a.size());
  EXPECT_NE(c, a);
}

}  // namespace
}  // namespace motion
