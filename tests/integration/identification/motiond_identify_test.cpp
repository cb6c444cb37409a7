// `motionctl identify` against the real motiond: the daemon on the simulated bus (the UR5-like
// arm with friction, computed torque with friction feedforward) and the real
// motionctl over DDS on a domain of this process's own, loopback and shared memory only.
// The identified URDF must load as a group's `model:` and predict the torques `motionctl record`
// recorded during the run; `motion-ident fit` must fit that same recording (its <axis>_tau_meas
// column is the drive's reading); the refusals and a stop end with their reasons, nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "config/loader.hpp"
#include "control/identification/identification_samples.hpp"
#include "control/identification/torque_validation.hpp"
#include "control/io/urdf_loader.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "tests/support/dds_domain.hpp"
#include "tests/support/subprocess.hpp"
#include "tools/motion-ident/record_csv.hpp"

namespace motion {
namespace {

using test::run_process;

const std::vector<std::string> kJoints{"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ident_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The UR5-like arm on the simulated bus under computed torque. With no `model` the laws take the
/// plant's own (ur5.urdf, the axes' friction as feedforward): the run to identify from. (The
/// group's model cannot be ur5.urdf apart from the plant here: a file without friction leaves
/// computed torque no feedforward, and 0.1 N m of Coulomb friction on the wrists' inertias of
/// 1e-4 kg m² is beyond what its feedback holds within the following-error limit.) With a
/// `model`, the same machine with that file as the group's model. The position ranges are the
/// identification study's self-collision-free bounds; every axis starts inside its range.
std::string arm_config(int domain, const std::string& model) {
  struct Axis {
    const char* name;
    double torque, lo, hi, start, coulomb, viscous;
  };
  const Axis axes[] = {{"shoulder_pan", 150.0, -1.5, 1.5, 0.0, 0.5, 0.2},  {"shoulder_lift", 150.0, -2.6, -0.6, -1.6, 0.5, 0.2},
                       {"elbow", 150.0, -1.2, 1.2, 0.0, 0.5, 0.2},        {"wrist_1", 28.0, -2.0, 0.5, -0.7, 0.1, 0.05},
                       {"wrist_2", 28.0, -1.5, 1.5, 0.0, 0.1, 0.05},      {"wrist_3", 28.0, -1.5, 1.5, 0.0, 0.1, 0.05}};
  std::ostringstream y;
  y << "clock: real\nlog:\n  level: info\n  status_interval_s: 2.0\n"
    << "dds:\n  domain_id: " << domain
    << "\n  shared_memory: true\n  udp_interfaces: [127.0.0.1]\n  initial_peers: [127.0.0.1]\n"
       "  state_decimation: 1\n  state_batch: 10\n  stats_rate_hz: 1.0\naxes:\n";
  for (const Axis& a : axes) {
    y << "  - name: " << a.name << "\n    torque_limit_nm: " << a.torque
      << "\n    velocity_limit_rad_s: 3.0\n    acceleration_limit_rad_s2: 8.0\n    jerk_limit_rad_s3: 80.0\n"
      << "    position_min_rad: " << a.lo << "\n    position_max_rad: " << a.hi << "\n    initial_position_rad: " << a.start
      << "\n    following_error_limit_rad: 0.1\n    friction: {coulomb_nm: " << a.coulomb << ", viscous_nm_s: " << a.viscous << "}\n";
  }
  y << "buses:\n  - name: sim0\n    backend: sim\n    plant: chain\n    robot: " << MOTION_ROBOTS_DIR << "/ur5.urdf\n"
    << "    substeps: 5\n    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]\n"
    << "groups:\n  - name: arm\n    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]\n"
    << (model.empty() ? "    friction_feedforward: true\n" : "    model: " + model + "\n") << "    law: ctc\n    ctc:\n      gains:\n";
  for (int i = 0; i < 6; ++i) y << "        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}\n";
  y << "program:\n  enabled: false\n  group: arm\n  waypoints:\n    - [0.0, -1.6, 0.0, -0.7, 0.0, 0.0]\n";
  return y.str();
}

class MotiondIdentify : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = test::reserved_dds_domain();
    config_path_ = temp_path("motiond.yaml");
    std::ofstream(config_path_) << arm_config(domain_, "");
    daemon_log_ = temp_path("motiond.log");
    daemon_ = std::make_unique<test::BackgroundProcess>(MOTIOND_PATH, std::vector<std::string>{"--config", config_path_},
                                                        daemon_log_);
  }
  void TearDown() override {
    EXPECT_EQ(daemon_->terminate(), 0) << read_file(daemon_log_);
    std::filesystem::remove(config_path_);
    std::filesystem::remove(daemon_log_);
  }
  test::ProcessResult ctl(std::vector<std::string> args) {
    args.insert(args.begin(), {"--domain", std::to_string(domain_), "--timeout", "20"});
    return run_process(MOTIONCTL_PATH, args);
  }
  std::vector<std::string> ctl_args(std::vector<std::string> args) {
    args.insert(args.begin(), {"--domain", std::to_string(domain_), "--timeout", "20"});
    return args;
  }
  void enable() {
    ASSERT_EQ(ctl({"enable"}).exit_code, 0);
    for (int i = 0; i < 80; ++i) {
      const auto r = ctl({"--json", "status"});
      const auto at = r.output.find('{');
      if (at != std::string::npos) {
        const auto j = nlohmann::json::parse(r.output.substr(at), nullptr, false);
        if (j.is_object() && j.value("group_state", "") == "enabled") return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    FAIL() << "the group did not enable";
  }
  int domain_ = 0;
  std::string config_path_, daemon_log_;
  std::unique_ptr<test::BackgroundProcess> daemon_;
};

/// The JSON object motionctl printed last on stdout (its stderr carries the progress).
nlohmann::json last_json(const std::string& output) {
  const auto at = output.rfind("\n{");
  const std::string text = output.substr(at == std::string::npos ? output.find('{') : at + 1);
  const auto end = text.find('\n');
  return nlohmann::json::parse(text.substr(0, end), nullptr, false);
}

TEST_F(MotiondIdentify, WritesAModelThatPredictsTheRecordedTorques) {
  enable();
  const std::string urdf = temp_path("arm_id.urdf");
  const std::string csv = temp_path("run.csv");
  // motionctl record beside the run, from before the identify until after it has ended (how long
  // the design, the move to the start, the excitation and the fit take depends on the machine's
  // load): SIGTERM ends the recording and it writes what it has.
  const std::string record_log = temp_path("record.log");
  test::BackgroundProcess record(MOTIONCTL_PATH, ctl_args({"record", "--duration", "600", "--out", csv}), record_log);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto r = ctl({"--json", "identify", "--duration", "6", "--out", urdf});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const int recorded = record.terminate();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json outcome = last_json(r.output);
  ASSERT_TRUE(outcome.is_object()) << r.output;
  EXPECT_EQ(outcome.value("outcome", ""), "done") << r.output;
  EXPECT_NE(r.output.find("identify: exciting"), std::string::npos) << "progress shown";
  // motiond's own R² (the fit's samples against the model it wrote) is reported per joint.
  ASSERT_EQ(outcome["r_squared"].size(), kJoints.size()) << r.output;
  for (const auto& j : kJoints) EXPECT_GT(outcome["r_squared"].value(j, 0.0), 0.9) << j;

  // The file loads as a group's `model:` (the loader's check of its joints against the plant's).
  ASSERT_TRUE(std::filesystem::exists(urdf));
  EXPECT_NO_THROW(config::load_string(arm_config(domain_, urdf), temp_path("with_model.yaml"), daemon::config_checks()));
  const control::ChainModel identified = control::load_urdf(urdf);

  // Its torques against what the drives reported over the whole recording (hold, the move to the
  // start, the excitation): a second look at data motiond's fit did not choose.
  ASSERT_EQ(recorded, 0) << read_file(record_log);
  EXPECT_NE(read_file(record_log).find("ended early by a signal"), std::string::npos) << read_file(record_log);
  const ident::Recording recording = ident_tool::read_recording_csv(csv, kJoints);
  EXPECT_EQ(recording.torque_timing, ident::TorqueTiming::kMeasured) << "the <axis>_tau_meas column is read";
  ident::SampleReport report;
  const ident::IdentificationSamples samples = ident::prepare_samples(recording, ident::SampleOptions{}, report);
  ASSERT_GT(samples.rows(), 500);
  const std::vector<ident::JointFit> fits = ident::compare_torques(samples.tau, ident::predicted_torque(identified, samples));
  for (std::size_t j = 0; j < fits.size(); ++j) EXPECT_GT(fits[j].r_squared, 0.9) << kJoints[j];
  std::printf("motiond: %s; condition number %.4g\nR^2 per joint, motiond's fit | the whole recording (%lld states):\n",
              outcome.value("message", "").c_str(), outcome.value("condition_number", 0.0), static_cast<long long>(samples.rows()));
  for (std::size_t j = 0; j < fits.size(); ++j) {
    std::printf("  %-14s %.6f | %.6f\n", kJoints[j].c_str(), outcome["r_squared"].value(kJoints[j], 0.0), fits[j].r_squared);
  }

  // motion-ident fit takes the same recording.
  const std::string refit = temp_path("refit.urdf");
  std::vector<std::string> fit_args{"fit", "--robot", std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf", "--record", csv, "--out", refit, "--axes"};
  fit_args.insert(fit_args.end(), kJoints.begin(), kJoints.end());
  const auto fit = run_process(MOTION_IDENT_PATH, fit_args);
  EXPECT_EQ(fit.exit_code, 0) << fit.output;
  EXPECT_NO_THROW(control::load_urdf(refit));
  for (const auto& f : {urdf, csv, refit, record_log}) std::filesystem::remove(f);
}

TEST_F(MotiondIdentify, RefusalsAndAStopSayWhyAndWriteNothing) {
  const std::string urdf = temp_path("never.urdf");
  auto refused = [&](std::vector<std::string> args, const std::string& reason) {
    args.insert(args.begin(), "identify");
    const auto r = ctl(args);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(reason), std::string::npos) << r.output;
  };
  refused({"--duration", "5", "--out", urdf}, "enable first");
  enable();
  refused({"--duration", "0", "--out", urdf}, "duration 0 s is not positive");
  refused({"--duration", "-2", "--out", urdf}, "is not positive");
  refused({"--duration", "5", "--out", "relative.urdf"}, "is not absolute");
  refused({"--duration", "5", "--out", "/nonexistent-dir/x.urdf"}, "does not exist");
  refused({"--duration", "5", "--group", "other", "--out", urdf}, "unknown group 'other'");
  EXPECT_FALSE(std::filesystem::exists(urdf));

  // A stop while the excitation plays ends the run: failed, the reason given, nothing written.
  const std::string log = temp_path("identify.log");
  test::BackgroundProcess run(MOTIONCTL_PATH, ctl_args({"identify", "--duration", "20", "--out", urdf}), log);
  bool exciting = false;
  for (int i = 0; i < 1200 && !exciting; ++i) {
    exciting = read_file(log).find("identify: exciting") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(exciting) << read_file(log) << read_file(daemon_log_);
  // A second run while this one plays is refused, naming the one running.
  refused({"--duration", "5", "--out", urdf}, "wait for the motion to end");
  ASSERT_EQ(ctl({"stop"}).exit_code, 0);
  bool failed = false;
  for (int i = 0; i < 200 && !failed; ++i) {
    failed = read_file(log).find("identification failed") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const std::string text = read_file(log);
  EXPECT_TRUE(failed) << text;
  EXPECT_NE(text.find("the group left enabled (stopping)"), std::string::npos) << text;
  EXPECT_EQ(run.wait(), 1) << text;  // motionctl exits by itself once it has said why
  EXPECT_FALSE(std::filesystem::exists(urdf));
  std::filesystem::remove(log);
}

}  // namespace
}  // namespace motion
