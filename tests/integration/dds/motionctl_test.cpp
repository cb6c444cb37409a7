// motionctl as a user runs it: a separate process against the fake daemon in this one.

#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dds_fixture.hpp"

namespace motion::dds::testing {
namespace {

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

class MotionctlTest : public DdsTest {
 protected:
  void SetUp() override {
    DdsTest::SetUp();
    char tmpl[] = "/tmp/motionctl-test-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    DdsTest::TearDown();
    std::filesystem::remove_all(dir_);
  }

  CliRun motionctl(const std::string& args) {
    const std::string err_file = dir_ + "/stderr";
    const std::string cmd = std::string(MOTIONCTL_PATH) + " --domain " + std::to_string(domain_) + " " + args + " 2>" + err_file;
    CliRun r;
    FILE* p = popen(cmd.c_str(), "r");
    if (p == nullptr) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int raw = pclose(p);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream e(err_file);
    std::stringstream ss;
    ss << e.rdbuf();
    r.err = ss.str();
    return r;
  }

  std::string dir_;
};

TEST_F(MotionctlTest, StatusJsonListsTheAxes) {
  start_daemon();
  CliRun r = motionctl("--json status");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("axes"));
  ASSERT_EQ(j["axes"].size(), 2u);
  EXPECT_EQ(j["axes"][0]["name"], "shoulder");
  EXPECT_EQ(j["axes"][1]["name"], "elbow");
  EXPECT_EQ(j["group_state"], "disabled");
  CliRun table = motionctl("status");
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("elbow"), std::string::npos);
}

TEST_F(MotionctlTest, GlobalOptionsMayFollowTheSubcommand) {
  start_daemon();
  // As the README and users write them: after the subcommand, and after a nested one.
  for (const std::string& args : {std::string("status --json"), std::string("status --timeout 5 --json"),
                                  std::string("gains get --json")}) {
    CliRun r = motionctl(args);
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    auto j = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(j.is_object()) << args << ": " << r.out;
    ASSERT_EQ(j["axes"].size(), 2u) << args;
    EXPECT_EQ(j["axes"][1]["name"], "elbow") << args;
  }
  // A subcommand's own option is still its own, and an unknown one is still an error.
  CliRun bad = motionctl("status --no-such-option");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("--no-such-option"), std::string::npos) << bad.err;
}

TEST_F(MotionctlTest, EnableAndMoveByName) {
  start_daemon();
  ASSERT_EQ(motionctl("enable").status, 0);
  ASSERT_TRUE(eventually([&] { return daemon_->group_state() == GroupState::kEnabled; }));
  CliRun r = motionctl("move --axis elbow --position 0.3 --velocity 2");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(eventually([&] { return std::abs(daemon_->position(1) - 0.3) < 1e-6; }));
  r = motionctl("--json move --axis 0 --position -0.2");  // by index
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["accepted"], true);
  ASSERT_TRUE(eventually([&] { return std::abs(daemon_->position(0) + 0.2) < 1e-6; }));
}

TEST_F(MotionctlTest, RejectionExitsNonZeroWithTheDaemonsReason) {
  start_daemon();
  ASSERT_EQ(motionctl("enable").status, 0);
  ASSERT_TRUE(eventually([&] { return daemon_->group_state() == GroupState::kEnabled; }));
  const std::uint64_t applied = daemon_->commands_applied();
  CliRun r = motionctl("move --axis elbow --position 9");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("out_of_limits"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("elbow"), std::string::npos) << r.err;
  r = motionctl("move --axis wrist --position 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown_axis"), std::string::npos) << r.err;
  EXPECT_EQ(daemon_->commands_applied(), applied);
  EXPECT_EQ(daemon_->position(1), 0.0);
}

TEST_F(MotionctlTest, NoDaemonIsAClearErrorWithinTheTimeout) {
  const auto t0 = std::chrono::steady_clock::now();
  CliRun r = motionctl("--timeout 0.5 status");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no motiond found"), std::string::npos) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}

TEST_F(MotionctlTest, RecordWritesEveryCycleAndPlotMakesAPng) {
  start_daemon();
  ASSERT_EQ(motionctl("enable").status, 0);
  const std::string csv = dir_ + "/rec.csv";
  CliRun r = motionctl("--json record --duration 1 --out " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("recording"), std::string::npos);  // the progress line
  auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["missing_cycles"], 0);

  std::ifstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("cycle,t_s,shoulder_q,shoulder_qd,shoulder_tau,shoulder_ref,shoulder_ferr,shoulder_state,elbow_q", 0), 0u);
  // The drives' torque readings after both axes' six columns.
  EXPECT_EQ(line.substr(line.size() - std::string(",shoulder_tau_meas,elbow_tau_meas").size()), ",shoulder_tau_meas,elbow_tau_meas");
  std::uint64_t previous = 0, rows = 0;
  while (std::getline(in, line)) {
    const std::uint64_t cycle = std::stoull(line.substr(0, line.find(',')));
    if (rows > 0) {
      ASSERT_EQ(cycle, previous + 1) << "row " << rows;
    }
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 15);  // 2 + 6 per axis + 1 per axis
    previous = cycle;
    ++rows;
  }
  EXPECT_EQ(rows, summary["cycles"].get<std::uint64_t>());
  EXPECT_GT(rows, 0u);

  const std::string png = dir_ + "/rec.png";
  CliRun p = motionctl("plot " + csv + " --out " + png);
  ASSERT_EQ(p.status, 0) << p.err;
  std::ifstream img(png, std::ios::binary);
  char magic[8] = {};
  img.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST_F(MotionctlTest, GainsSetThenGet) {
  start_daemon();
  ASSERT_EQ(motionctl("gains set --axis elbow --kp 250 --ki 3 --kd 25").status, 0);
  ASSERT_TRUE(eventually([&] { return daemon_->gains(1).kp == 250.0; }));
  ASSERT_TRUE(eventually([&] {
    CliRun r = motionctl("--json gains get");
    if (r.status != 0) return false;
    auto j = nlohmann::json::parse(r.out);
    return j["axes"][1]["name"] == "elbow" && j["axes"][1]["kp"] == 250.0 && j["axes"][0]["kp"] == 100.0;
  }));
}

TEST_F(MotionctlTest, WithSecurityTheMonitorReadsAndTheOperatorCommands) {
  const std::string pki = dir_ + "/pki";
  ASSERT_EQ(std::system((std::string(MOTION_PKI_SCRIPT) + " " + pki + " > /dev/null").c_str()), 0);
  FakeMotiond::Options o;
  o.participant = participant_config(domain_, "motiond");
  o.participant.security = SecurityConfig::from_pki_dir(pki, "motiond");
  o.telemetry = fast_stats();
  daemon_ = std::make_unique<FakeMotiond>(o);

  CliRun status = motionctl("--pki " + pki + " --identity monitor --json status");
  ASSERT_EQ(status.status, 0) << status.err;
  EXPECT_EQ(nlohmann::json::parse(status.out)["axes"].size(), 2u);  // stdout is pure JSON

  CliRun refused = motionctl("--pki " + pki + " --identity monitor enable");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("not permitted"), std::string::npos) << refused.err;
  EXPECT_EQ(daemon_->command_counters().received, 0u);

  CliRun plain = motionctl("--timeout 1 status");  // no security at all: finds nobody
  EXPECT_EQ(plain.status, 2);

  CliRun ok = motionctl("--pki " + pki + " --identity operator enable");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(eventually([&] { return daemon_->group_state() == GroupState::kEnabled; }));
}

}  // namespace
}  // namespace motion::dds::testing
