// motiond over DDS as an operator meets it: the real daemon on the simulated bus, driven by
// the real motionctl, on a domain of this test's own (shared memory and loopback only).
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "config/loader.hpp"
#include "rt/sanitizer.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/subprocess.hpp"

namespace {

using motion::test::run_process;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_dds_" + name)).string();
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

class MotiondDds : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = std::to_string(motion::test::reserved_dds_domain());
    std::string text(motion::config::embedded_default_yaml());
    replace(text, "domain_id: 0", "domain_id: " + domain_);
    replace(text, "program:\n  enabled: true", "program:\n  enabled: false");
    // Computed torque prepared beside PID, for set-law.
    replace(text, "    pid:\n      anti_windup",
            "    ctc:\n      gains:\n        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n"
            "        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}\n    pid:\n      anti_windup");
    config_path_ = temp_path("motiond.yaml");
    std::ofstream(config_path_) << text;
    daemon_ = std::make_unique<motion::test::BackgroundProcess>(
        MOTIOND_PATH, std::vector<std::string>{"--config", config_path_, "--clock", "real"}, temp_path("motiond.log"));
  }
  void TearDown() override {
    if (daemon_) {
      EXPECT_EQ(daemon_->terminate(), 0);
    }
    std::filesystem::remove(config_path_);
  }
  motion::test::ProcessResult ctl(std::vector<std::string> args) {
    args.insert(args.begin(), {"--domain", domain_, "--timeout", "15"});
    return run_process(MOTIONCTL_PATH, args);
  }
  nlohmann::json status() {
    const auto r = ctl({"--json", "status"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto start = r.output.find('{');
    return start == std::string::npos ? nlohmann::json{} : nlohmann::json::parse(r.output.substr(start), nullptr, false);
  }
  bool wait_for_state(const std::string& state) {
    for (int i = 0; i < 40; ++i) {
      const auto s = status();
      if (s.is_object() && s.value("group_state", "") == state) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return false;
  }
  std::string domain_;
  std::string config_path_;
  std::unique_ptr<motion::test::BackgroundProcess> daemon_;
};

TEST_F(MotiondDds, IsDiscoveredEnablesMovesRecordsAndRejectsWithAReason) {
  const auto first = status();
  ASSERT_TRUE(first.is_object());
  ASSERT_EQ(first["axes"].size(), 2u);
  EXPECT_EQ(first["axes"][0]["name"], "shoulder");
  EXPECT_EQ(first["axes"][1]["name"], "elbow");
  EXPECT_EQ(first["group_state"], "disabled");

  // Moving a disabled group is refused with its reason, and nothing moves.
  const auto refused = ctl({"move", "--axis", "elbow", "--position", "0.5"});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("state"), std::string::npos) << refused.output;

  ASSERT_EQ(ctl({"enable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("enabled"));

  // Beyond the soft limit: refused, reason named.
  const auto too_far = ctl({"move", "--axis", "elbow", "--position", "10"});
  EXPECT_NE(too_far.exit_code, 0);
  EXPECT_NE(too_far.output.find("limit"), std::string::npos) << too_far.output;

  const auto moved = ctl({"move", "--axis", "elbow", "--position", "0.5"});
  ASSERT_EQ(moved.exit_code, 0) << moved.output;
  const std::string csv = temp_path("record.csv");
  const auto recorded = ctl({"record", "--duration", "3", "--out", csv});
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  EXPECT_GT(rows, 2000u);  // about every cycle of 3 s at 1 kHz
  EXPECT_NE(header.find("elbow"), std::string::npos) << header;
  ASSERT_TRUE(wait_for_state("enabled"));
  const auto after = status();
  EXPECT_NEAR(after["axes"][1]["position_rad"].get<double>(), 0.5, 0.01);
  EXPECT_NEAR(after["axes"][0]["position_rad"].get<double>(), 0.0, 0.01);  // the shoulder stayed
  std::filesystem::remove(csv);
}

TEST_F(MotiondDds, TrajectoryAndLawChangeAsAnOperatorSendsThem) {
  ASSERT_EQ(ctl({"enable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("enabled"));
  // 1 rad in 50 ms is far beyond the elbow's limits: refused before anything moves, with why.
  const auto too_fast = ctl({"trajectory", "--axis", "elbow", "--point", "0.05:1.0"});
  EXPECT_NE(too_fast.exit_code, 0);
  EXPECT_NE(too_fast.output.find("limits"), std::string::npos) << too_fast.output;
  const auto path = ctl({"trajectory", "--axis", "elbow", "--point", "1.0:0.3", "--point", "2.0:0.5"});
  ASSERT_EQ(path.exit_code, 0) << path.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  ASSERT_TRUE(wait_for_state("enabled"));
  auto now = status();
  EXPECT_NEAR(now["axes"][1]["position_rad"].get<double>(), 0.5, 0.01);

  // A law changes only while the group is disabled.
  const auto while_enabled = ctl({"law", "set", "ctc"});
  EXPECT_NE(while_enabled.exit_code, 0);
  EXPECT_NE(while_enabled.output.find("disabled"), std::string::npos) << while_enabled.output;
  ASSERT_EQ(ctl({"disable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("disabled"));
  const auto unknown = ctl({"law", "set", "magic"});
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("known: pid, ctc"), std::string::npos) << unknown.output;
  ASSERT_EQ(ctl({"law", "set", "ctc"}).exit_code, 0);
  bool ctc = false;
  for (int i = 0; i < 20 && !ctc; ++i) {  // motiond/stats comes once a second
    const auto g = ctl({"--json", "gains", "get"});
    const auto start = g.output.find('{');
    if (start != std::string::npos) ctc = nlohmann::json::parse(g.output.substr(start), nullptr, false).value("law", "") == "ctc";
    if (!ctc) std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  EXPECT_TRUE(ctc) << "motiond/stats names the law in use";
  // And the arm moves under computed torque.
  ASSERT_EQ(ctl({"enable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("enabled"));
  ASSERT_EQ(ctl({"move", "--axis", "elbow", "--position", "0.0"}).exit_code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_TRUE(wait_for_state("enabled"));
  now = status();
  EXPECT_NEAR(now["axes"][1]["position_rad"].get<double>(), 0.0, 0.01);
}

// A group without kinematics has no tool point: the state says so, a Cartesian move is refused.
TEST_F(MotiondDds, AGroupWithoutKinematicsHasNoToolPointAndRefusesCartesianMoves) {
  const auto first = status();
  ASSERT_TRUE(first.is_object());
  ASSERT_TRUE(first.contains("tcp"));
  EXPECT_TRUE(first["tcp"].is_null());
  ASSERT_EQ(ctl({"enable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("enabled"));
  const auto refused = ctl({"move", "--cartesian", "0.5,0,0"});
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("no kinematics"), std::string::npos) << refused.output;
}

// Impedance commands reach a group whose law is PID: refused with the reason, nothing changes.
TEST_F(MotiondDds, ImpedanceCommandsAreRefusedWhenTheLawIsNotImpedance) {
  const auto gains = ctl({"--json", "impedance", "set", "--axis", "z", "--stiffness", "1000", "--damping", "60"});
  EXPECT_EQ(gains.exit_code, 1) << gains.output;
  EXPECT_NE(gains.output.find("\"wrong_state\""), std::string::npos) << gains.output;
  EXPECT_NE(gains.output.find("the law in use is pid, not impedance"), std::string::npos) << gains.output;
  ASSERT_EQ(ctl({"enable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("enabled"));
  const auto force = ctl({"force", "--axis", "z", "--target", "10"});
  EXPECT_EQ(force.exit_code, 1) << force.output;
  EXPECT_NE(force.output.find("not impedance"), std::string::npos) << force.output;
  EXPECT_TRUE(status()["impedance"].is_null());
}

// The UR5 on the table (config/examples/ur5_impedance.yaml) as an operator sets its impedance
// and its contact force.
class MotiondImpedanceDds : public MotiondDds {
 protected:
  void SetUp() override {
    if (MOTION_ASAN || MOTION_TSAN) {
      // Sanitized, the six-joint chain's contact plant and law do not keep a 1 ms period, and a
      // longer one breaks the example's own discrete-time rule; the unsanitized build runs it.
      GTEST_SKIP() << "the UR5 impedance example needs an unsanitized build to keep its 1 ms period";
    }
    domain_ = std::to_string(motion::test::reserved_dds_domain());
    std::ifstream in(std::string(MOTION_EXAMPLES_DIR) + "/ur5_impedance.yaml");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    replace(text, "robot: ../robots/ur5.urdf", "robot: " + std::string(MOTION_EXAMPLES_DIR) + "/../robots/ur5.urdf");
    text += "dds:\n  domain_id: " + domain_ + "\n";
    config_path_ = temp_path("ur5_impedance.yaml");
    std::ofstream(config_path_) << text;
    daemon_ = std::make_unique<motion::test::BackgroundProcess>(
        MOTIOND_PATH, std::vector<std::string>{"--config", config_path_, "--clock", "real"}, temp_path("ur5_impedance.log"));
  }
};

TEST_F(MotiondImpedanceDds, GainsAndForceTargetsAreCheckedByTheLawsRulesAndTheStateCarriesTheWrench) {
  // The program enables the arm and presses it on the table.
  ASSERT_TRUE(wait_for_state("enabled"));
  std::this_thread::sleep_for(std::chrono::milliseconds(3000));
  ASSERT_TRUE(wait_for_state("enabled"));
  const auto resting = status();
  ASSERT_TRUE(resting["impedance"].is_object()) << resting.dump();
  ASSERT_TRUE(resting["tcp"]["quaternion_wxyz"].is_array()) << resting.dump();
  double norm = 0.0;
  for (const auto& q : resting["tcp"]["quaternion_wxyz"]) norm += q.get<double>() * q.get<double>();
  EXPECT_NEAR(norm, 1.0, 1e-9);
  EXPECT_GT(resting["impedance"]["wrench"]["fz_n"].get<double>(), 1.0) << resting.dump();  // on the table
  EXPECT_TRUE(resting["impedance"]["force_target_n"]["z"].is_null());

  // sqrt(2e6 / 3 kg) at 1 ms: rho*T = 0.82, beyond the rule.
  const auto stiff = ctl({"--json", "impedance", "set", "--axis", "z", "--stiffness", "2e6", "--damping", "100"});
  EXPECT_EQ(stiff.exit_code, 1) << stiff.output;
  EXPECT_NE(stiff.output.find("\"out_of_limits\""), std::string::npos) << stiff.output;
  EXPECT_NE(stiff.output.find("too fast for the control period"), std::string::npos) << stiff.output;
  const auto rotation = ctl({"force", "--axis", "rx", "--target", "5"});
  EXPECT_EQ(rotation.exit_code, 1) << rotation.output;
  EXPECT_NE(rotation.output.find("unknown task axis"), std::string::npos) << rotation.output;
  const auto hard = ctl({"force", "--axis", "z", "--target", "100000"});
  EXPECT_EQ(hard.exit_code, 1) << hard.output;
  EXPECT_NE(hard.output.find("out_of_limits"), std::string::npos) << hard.output;
  EXPECT_NE(hard.output.find("would need"), std::string::npos) << hard.output;
  EXPECT_TRUE(status()["impedance"]["force_target_n"]["z"].is_null());  // nothing changed

  const auto force = ctl({"--json", "force", "--axis", "z", "--target", "12"});
  ASSERT_EQ(force.exit_code, 0) << force.output;
  EXPECT_NE(force.output.find("\"accepted\":true"), std::string::npos) << force.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(4000));  // the force loop's 2 rad/s, several time constants
  const auto pressing = status();
  EXPECT_EQ(pressing["impedance"]["force_target_n"]["z"].get<double>(), 12.0) << pressing.dump();
  // The sensed force, noise (0.1 N) and a reading's tare error aside.
  EXPECT_NEAR(pressing["impedance"]["wrench"]["fz_n"].get<double>(), 12.0, 0.5) << pressing.dump();
  const auto text = ctl({"status"});
  EXPECT_NE(text.output.find("target (N)  x position  y position  z 12.000"), std::string::npos) << text.output;

  ASSERT_EQ(ctl({"force", "clear", "--axis", "z"}).exit_code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(status()["impedance"]["force_target_n"]["z"].is_null());
  const auto softer = ctl({"impedance", "set", "--axis", "z", "--stiffness", "1500", "--damping", "94"});
  EXPECT_EQ(softer.exit_code, 0) << softer.output;
  ASSERT_TRUE(wait_for_state("enabled"));
}

// The delta-3 example, program off, as an operator drives its tool point.
class MotiondDeltaDds : public MotiondDds {
 protected:
  void SetUp() override {
    domain_ = std::to_string(motion::test::reserved_dds_domain());
    std::ifstream in(std::string(MOTION_EXAMPLES_DIR) + "/delta_circle.yaml");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    replace(text, "robot: ../robots/delta3.yaml", "robot: " + std::string(MOTION_EXAMPLES_DIR) + "/../robots/delta3.yaml");
    replace(text, "program:\n  group: delta", "program:\n  enabled: false\n  group: delta");
    if (MOTION_ASAN || MOTION_TSAN) {
      // Sanitized at -O1, ten RK4 steps of the delta's rigid model take about 3 ms a cycle (one
      // step 0.3 ms): one step in a 2 ms period keeps the real-time loop on time. The commands
      // and their checks, this test's subject, do not depend on either.
      replace(text, "substeps: 10", "substeps: 1");
      text += "rt:\n  period_us: 2000\n";
    }
    text += "dds:\n  domain_id: " + domain_ + "\n";
    config_path_ = temp_path("delta.yaml");
    std::ofstream(config_path_) << text;
    daemon_ = std::make_unique<motion::test::BackgroundProcess>(
        MOTIOND_PATH, std::vector<std::string>{"--config", config_path_, "--clock", "real"}, temp_path("delta.log"));
  }
  std::array<double, 3> tcp() {
    const auto s = status();
    EXPECT_TRUE(s.is_object() && s["tcp"].is_object()) << s.dump();
    if (!s.is_object() || !s["tcp"].is_object()) return {};
    return {s["tcp"]["x_m"].get<double>(), s["tcp"]["y_m"].get<double>(), s["tcp"]["z_m"].get<double>()};
  }
};

TEST_F(MotiondDeltaDds, CartesianMovesAreCheckedBeforeAnythingMovesAndTheStateCarriesTheToolPoint) {
  const auto home = tcp();
  EXPECT_LT(home[2], 0.0);  // the platform hangs below the base
  const auto disabled = ctl({"move", "--cartesian", "0.03,0.02,-0.5"});
  EXPECT_EQ(disabled.exit_code, 1) << disabled.output;
  EXPECT_NE(disabled.output.find("enable first"), std::string::npos) << disabled.output;

  const auto enable = ctl({"enable"});
  ASSERT_EQ(enable.exit_code, 0) << enable.output;
  ASSERT_TRUE(wait_for_state("enabled"));
  const auto before = tcp();
  // Straight down to 2 m below the base: the arms reach their joint limits on the way (before
  // the forearms are stretched), so it is refused with where on the line and why; nothing moved.
  const auto far = ctl({"move", "--cartesian", "0,0,-2"});
  EXPECT_EQ(far.exit_code, 1) << far.output;
  EXPECT_NE(far.output.find("outside the joint limits at s = "), std::string::npos) << far.output;
  EXPECT_NE(far.output.find("out_of_limits"), std::string::npos) << far.output;
  const auto too_quick = ctl({"move", "--cartesian", "0.03,0.02,-0.5", "--duration", "0.01"});
  EXPECT_EQ(too_quick.exit_code, 1) << too_quick.output;
  EXPECT_NE(too_quick.output.find("needs at least"), std::string::npos) << too_quick.output;
  const auto other = ctl({"move", "--cartesian", "0.03,0.02,-0.5", "--group", "nope"});
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_NE(other.output.find("unknown group"), std::string::npos) << other.output;
  const auto still = tcp();
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(still[k], before[k], 1e-4) << k;  // nothing moved

  const auto moved = ctl({"move", "--cartesian", "0.03,0.02,-0.5", "--group", "delta", "--duration", "1.0"});
  ASSERT_EQ(moved.exit_code, 0) << moved.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_TRUE(wait_for_state("enabled"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto there = tcp();
  const double goal[3] = {0.03, 0.02, -0.5};
  // At rest model (b) holds gravity exactly and friction is zero: the quantum through J remains.
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(there[k], goal[k], 1e-3) << k;
  // The text view shows it too.
  const auto text = ctl({"status"});
  EXPECT_NE(text.output.find("tcp (m)"), std::string::npos) << text.output;
}

}  // namespace

// The compliant gantry example, program off, as an operator presses its tool on the table.
class MotiondCompliantDds : public MotiondDds {
 protected:
  void SetUp() override {
    domain_ = std::to_string(motion::test::reserved_dds_domain());
    std::ifstream in(std::string(MOTION_EXAMPLES_DIR) + "/compliant_gantry.yaml");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    replace(text, "feedforward: learned/compliant_gantry.yaml",
            "feedforward: " + std::string(MOTION_EXAMPLES_DIR) + "/learned/compliant_gantry.yaml");
    replace(text, "program:\n  group: gantry", "program:\n  enabled: false\n  group: gantry");
    text += "dds:\n  domain_id: " + domain_ + "\n";
    config_path_ = temp_path("compliant_gantry.yaml");
    std::ofstream(config_path_) << text;
    daemon_ = std::make_unique<motion::test::BackgroundProcess>(
        MOTIOND_PATH, std::vector<std::string>{"--config", config_path_, "--clock", "real"}, temp_path("compliant.log"));
  }
};

TEST_F(MotiondCompliantDds, ForceTargetsReachTheCompliantLawAndItsRefusalsSayWhy) {
  const auto disabled = ctl({"force", "--axis", "z", "--target", "40"});
  EXPECT_EQ(disabled.exit_code, 1) << disabled.output;  // the cycle refuses it: not tracking
  ASSERT_EQ(ctl({"enable"}).exit_code, 0);
  ASSERT_TRUE(wait_for_state("enabled"));
  const double start_z = status()["axes"][2]["position_rad"].get<double>();

  const auto gains = ctl({"impedance", "set", "--axis", "z", "--stiffness", "1500", "--damping", "94"});
  EXPECT_EQ(gains.exit_code, 1) << gains.output;
  EXPECT_NE(gains.output.find("compliant_force"), std::string::npos) << gains.output;
  const auto zero = ctl({"force", "--axis", "z", "--target", "0"});
  EXPECT_EQ(zero.exit_code, 1) << zero.output;
  EXPECT_NE(zero.output.find("out_of_limits"), std::string::npos) << zero.output;

  // 40 N on the table 5 mm below the tool: the approach (at 3.5 mm/s) and the contact take about
  // 2 s; pressed, the axis sits below the start by the gap and the mount's compression.
  ASSERT_EQ(ctl({"force", "--axis", "z", "--target", "40"}).exit_code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(4000));
  const auto pressed = status();
  EXPECT_EQ(pressed["group_state"], "enabled") << pressed.dump();
  EXPECT_LT(pressed["axes"][2]["position_rad"].get<double>(), start_z - 0.005) << pressed.dump();
  // The state carries the law's target and the force it senses (the table's on the tool).
  EXPECT_EQ(pressed["impedance"]["force_target_n"]["z"].get<double>(), 40.0) << pressed.dump();
  EXPECT_NEAR(pressed["impedance"]["wrench"]["fz_n"].get<double>(), 40.0, 0.02 * 40.0) << pressed.dump();
  EXPECT_TRUE(pressed["impedance"]["force_target_n"]["x"].is_null()) << pressed.dump();
  ASSERT_EQ(ctl({"force", "--axis", "z", "--target", "off"}).exit_code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(status()["group_state"], "enabled");
  EXPECT_TRUE(status()["impedance"]["force_target_n"]["z"].is_null());
}
