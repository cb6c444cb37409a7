// config/examples/compliant_gantry.yaml through motiond's own cycle on simulated time: the
// compliant-sensor cell's gantry on the simulated bus, run by law compliant_force with the
// feedforward the study learned (docs/compliant.md, "In the daemon").
//
//   - Free motion: the study's back-and-forth path along z, with the learned end-effector
//     feedforward and without it (the robot level only, the study's iteration 0). The error is
//     the true tool point's distance from the target x_t the law acts on (the reference its
//     preview delays), RMS over the run; the study's rule is that learning brings it to at most
//     10 % of the uncompensated error.
//   - Force: a force target of f_d on the table. The contact-scaled law settles where the
//     sensed force f̂ = f_d, i.e. at the true force (Ĉ_s / C_s) f_d with Ĉ_s the file's sensor
//     compliance; it must hold f_d within 2 %, and sit at that closed form within the sensor's
//     resolution on the contact displacement ((quantum + σ) / (C_s f_d), as the study judges).
//   - A feedforward file learned for another period or another axis order is refused at the
//     group's `feedforward` key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "config/errors.hpp"
#include "config/loader.hpp"
#include "daemon/assembly/assembly.hpp"
#include "daemon/assembly/buses/compliant_cell_bus_factory.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "drivers/sim/compliant_cell_bus.hpp"
#include "rt/clock.hpp"
#include "tests/support/text.hpp"

namespace motion {
namespace {

using daemon::GroupCommand;

std::string examples() { return std::string(MOTION_EXAMPLES_DIR); }

/// The example's text as if it were a file beside it (its feedforward path resolves there).
config::Config load_variant(const std::string& yaml, const std::string& dir = examples()) {
  return config::load_string(yaml, dir + "/compliant_gantry_variant.yaml", daemon::config_checks());
}

/// Every cycle: the truth of the cell (the bus's last reading) against what the law acts on.
class CellTask final : public rt::CycleTask {
 public:
  CellTask(daemon::MotionCycle& cycle, std::uint64_t last_cycle)
      : cycle_(cycle),
        bus_(dynamic_cast<const drivers::CompliantCellBus&>(cycle.bus(0))),
        law_(*cycle.group(0).compliant_law(0)),
        last_cycle_(last_cycle) {}
  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& phases) noexcept override {
    for (const auto& [at, command] : script) {
      if (at == t.cycle) cycle_.commands().try_push(command);
    }
    const bool more = cycle_.run_cycle(t, phases);
    state.push_back(cycle_.group(0).state());
    speed_m_s.push_back(bus_.robot().plant().velocity().norm());
    if (cycle_.group(0).state() == daemon::GroupState::kEnabled) {
      const control::RobotReading& r = bus_.reading();
      error_m.push_back((r.true_tcp_m - law_.target()).norm());
      force_n.push_back(r.contact_force_n.z());
    }
    rt::Event e;
    while (cycle_.events().pop(e)) {
      if (e.severity == rt::Severity::kFault || e.code == rt::EventCode::kCommandRejected) events.push_back(e);
    }
    daemon::CycleSample s;
    while (cycle_.samples().try_pop(s)) {
    }
    return more && t.cycle < last_cycle_;
  }
  std::vector<std::pair<std::uint64_t, GroupCommand>> script;
  std::vector<double> error_m, force_n, speed_m_s;
  std::vector<daemon::GroupState> state;
  std::vector<rt::Event> events;

 private:
  daemon::MotionCycle& cycle_;
  const drivers::CompliantCellBus& bus_;
  const control::CompliantForceLaw& law_;
  std::uint64_t last_cycle_;
};

void run(const config::Config& cfg, CellTask& task) {
  rt::SimClock clock;
  rt::CycleLoop loop(clock, daemon::loop_config(cfg, 0.0), task);
  loop.run();
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

/// RMS error of one pass of the back-and-forth path (the program once), with or without the
/// end-effector feedforward.
double free_motion_rms(bool end_effector) {
  std::string yaml = test::read_all(examples() + "/compliant_gantry.yaml");
  yaml = test::replace_once(yaml, "  repeat: true", "  repeat: false");
  if (!end_effector) {
    yaml = test::replace_once(yaml, "      impact_fraction: 0.2", "      impact_fraction: 0.2\n      end_effector_feedforward: false");
  }
  const config::Config cfg = load_variant(yaml);
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  // Up, dwell, down, and the delay and the ringing after the stop: 3 s at 4 ms.
  CellTask task(*cycle, 750);
  run(cfg, task);
  cycle->deactivate();
  for (const rt::Event& e : task.events) ADD_FAILURE() << rt::event_name(e.code) << " at cycle " << e.cycle;
  EXPECT_GT(task.error_m.size(), 600u);  // the group tracked the whole path
  return rms(task.error_m);
}

TEST(CompliantGantry, LearnedFeedforwardTracksTheBackAndForthPath) {
  const double with = free_motion_rms(true);
  const double without = free_motion_rms(false);
  RecordProperty("rms_error_mm_with", std::to_string(1e3 * with));
  RecordProperty("rms_error_mm_without", std::to_string(1e3 * without));
  EXPECT_GT(without, 0.0);
  EXPECT_LE(with, 0.1 * without) << "with " << 1e3 * with << " mm, without " << 1e3 * without << " mm";
}

TEST(CompliantGantry, ForceTargetHeldInSteadyState) {
  constexpr double kForce = 40.0;               // N, the study's f_d
  constexpr std::uint64_t kForceOn = 100;       // after 0.4 s at rest
  constexpr std::uint64_t kEnd = kForceOn + 875;  // 3.5 s: the 5 mm approach, contact and settling
  constexpr std::size_t kWindow = 50;           // the last 0.2 s are the steady state
  std::string yaml = test::read_all(examples() + "/compliant_gantry.yaml");
  yaml = yaml.substr(0, yaml.find("program:")) + "program:\n  enabled: false\n";
  const config::Config cfg = load_variant(yaml);
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  CellTask task(*cycle, kEnd);
  GroupCommand enable;
  enable.type = GroupCommand::Type::kEnable;
  enable.sequence = 1;
  GroupCommand force;
  force.type = GroupCommand::Type::kForceTarget;
  force.sequence = 2;
  force.task_axis = 2;
  force.force_n = kForce;
  task.script = {{1, enable}, {kForceOn, force}};
  run(cfg, task);
  cycle->deactivate();
  for (const rt::Event& e : task.events) ADD_FAILURE() << rt::event_name(e.code) << " at cycle " << e.cycle;
  ASSERT_GT(task.force_n.size(), kWindow);

  double mean = 0.0;
  for (std::size_t k = task.force_n.size() - kWindow; k < task.force_n.size(); ++k) mean += task.force_n[k];
  mean /= static_cast<double>(kWindow);
  const double peak = *std::max_element(task.force_n.begin(), task.force_n.end());
  RecordProperty("steady_force_n", std::to_string(mean));
  RecordProperty("peak_force_n", std::to_string(peak));
  EXPECT_NEAR(mean, kForce, 0.02 * kForce);
  EXPECT_LE(peak, 1.2 * kForce);  // the approach speed's rule: the impact peaks at 0.2 f_d

  const control::CompliantScenario cell = daemon::compliant_cell();
  const double true_cz = 1.0 / cell.robot.mount.stiffness_n_m.z();
  const double believed_cz = cycle->group(0).compliant_law(0)->config().feedforward.sensor_compliance_m_n.z();
  const double resolution = (cell.robot.sensor.resolution_m + cell.robot.sensor.noise_m) / (true_cz * kForce);
  EXPECT_NEAR(mean, believed_cz / true_cz * kForce, resolution * kForce);
}

// A disable in the middle of the up move: the stop ramps the reference to rest, and the drives
// are let go only once the law's delayed path has come to rest too, so the servos hold axes that
// no longer move (the speed when they are let go is a small fraction of the path's).
TEST(CompliantGantry, AStopLetsTheDrivesGoOnlyWhenTheDelayedPathIsAtRest) {
  std::string yaml = test::read_all(examples() + "/compliant_gantry.yaml");
  const config::Config cfg = load_variant(yaml);
  auto cycle = daemon::build_motion_cycle(cfg);
  cycle->activate();
  CellTask task(*cycle, 600);
  GroupCommand disable;
  disable.type = GroupCommand::Type::kDisable;
  disable.sequence = 1;
  task.script = {{60, disable}};  // 0.24 s into the run: the reference is in the up move
  run(cfg, task);
  cycle->deactivate();
  for (const rt::Event& e : task.events) ADD_FAILURE() << rt::event_name(e.code) << " at cycle " << e.cycle;
  const auto stopped = std::find(task.state.begin() + 60, task.state.end(), daemon::GroupState::kDisabled);
  ASSERT_NE(stopped, task.state.end());
  const auto k = static_cast<std::size_t>(stopped - task.state.begin());
  const double peak = *std::max_element(task.speed_m_s.begin(), task.speed_m_s.end());
  RecordProperty("stop_cycles", std::to_string(k - 60));
  RecordProperty("speed_when_let_go_m_s", std::to_string(task.speed_m_s[k]));
  EXPECT_GT(peak, 0.05);                          // it was moving
  EXPECT_LT(task.speed_m_s[k], 0.01 * peak);      // and had stopped when the drives were let go
  // After that the servos hold: nothing moves on.
  EXPECT_LT(task.speed_m_s.back(), 1e-3);
}

/// The error the loader reports for a config beside a feedforward file changed by `edit`.
config::ConfigError refusal(const std::string& from, const std::string& to) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("compliant_ff_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                "_" + std::to_string(std::hash<std::string>{}(to)));
  std::filesystem::create_directories(dir / "learned");
  const std::string file = test::read_all(examples() + "/learned/compliant_gantry.yaml");
  {
    std::ofstream out(dir / "learned" / "compliant_gantry.yaml");
    out << test::replace_once(file, from, to);
  }
  const std::string yaml = test::read_all(examples() + "/compliant_gantry.yaml");
  config::ConfigError error;
  try {
    (void)load_variant(yaml, dir.string());
    ADD_FAILURE() << "a file with '" << to << "' was accepted";
  } catch (const config::ConfigException& e) {
    EXPECT_EQ(e.errors().size(), 1u);
    if (!e.errors().empty()) error = e.errors().front();
  }
  std::filesystem::remove_all(dir);
  // Where the group's key is in the config's text.
  const auto at = yaml.find("    feedforward:");
  const int line = static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n')) + 1;
  EXPECT_EQ(error.key, "groups[0].feedforward");
  EXPECT_EQ(error.line, line);
  return error;
}

TEST(CompliantGantry, FeedforwardOfAnotherPeriodIsRefusedAtItsKey) {
  const config::ConfigError e = refusal("period_ns: 4000000", "period_ns: 2000000");
  EXPECT_NE(e.reason.find("period"), std::string::npos) << e.reason;
}

TEST(CompliantGantry, FeedforwardOfOtherAxesIsRefusedAtItsKey) {
  const config::ConfigError e = refusal("axes: [x, y, z]", "axes: [x, z, y]");
  EXPECT_NE(e.reason.find("axes"), std::string::npos) << e.reason;
}

}  // namespace
}  // namespace motion
