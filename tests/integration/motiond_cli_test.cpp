// motiond as its users meet it: the command line, exit codes, the exit summary and SIGTERM.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/hash.hpp"
#include "config/loader.hpp"
#include "tests/support/subprocess.hpp"

namespace {

using motion::test::ProcessResult;

ProcessResult run_motiond(const std::vector<std::string>& args, int term_after_ms = 0) {
  return motion::test::run_process(MOTIOND_PATH, args, term_after_ms);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + name)).string();
}

TEST(MotiondCli, SimulatedRunReportsCyclesAndTrackingError) {
  const std::string json_path = temp_path("stats.json");
  const ProcessResult r = run_motiond({"--duration", "3", "--clock", "sim", "--stats-json", json_path});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json_path);
  const auto j = nlohmann::json::parse(in);
  EXPECT_GE(j["cycles"].get<std::uint64_t>(), 2990u);
  EXPECT_EQ(j["period_ns"].get<std::int64_t>(), 1'000'000);
  for (const char* key : {"p50", "p99", "max"}) {
    EXPECT_TRUE(j["wake_latency_ns"].contains(key));
    EXPECT_TRUE(j["compute_ns"].contains(key));
  }
  ASSERT_EQ(j["axes"].size(), 2u);
  const auto cfg = motion::config::load_embedded_default();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(j["axes"][i]["name"], cfg.axes[i].name);
    const double rms = j["axes"][i]["rms_error_rad"];
    // Plausible: the arm moved and the error stayed well inside the following-error limit.
    EXPECT_GT(rms, 0.0);
    EXPECT_LT(rms, 0.1 * cfg.axes[i].following_error_limit_rad);
  }
  EXPECT_EQ(j["faults"].get<int>(), 0);
  EXPECT_NE(r.output.find("RMS tracking error"), std::string::npos);
  std::filesystem::remove(json_path);
}

TEST(MotiondCli, RunsAtEightKilohertz) {
  std::string text(motion::config::embedded_default_yaml());
  for (auto [from, to] : {std::pair{"period_us: 1000", "period_us: 125 "}, std::pair{"shift_us: 200", "shift_us: 40 "}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, std::string(from).size(), to);
  }
  const std::string cfg_path = temp_path("8khz.yaml");
  const std::string json_path = temp_path("8khz.json");
  std::ofstream(cfg_path) << text;
  const ProcessResult r = run_motiond({"--config", cfg_path, "--clock", "sim", "--duration", "1", "--stats-json", json_path});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json_path);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["period_ns"].get<std::int64_t>(), 125'000);
  EXPECT_GE(j["cycles"].get<std::uint64_t>(), 7990u);
  EXPECT_EQ(j["faults"].get<int>(), 0);
  std::filesystem::remove(cfg_path);
  std::filesystem::remove(json_path);
}

TEST(MotiondCli, SigtermRampsDownDisablesAndExitsZero) {
  const ProcessResult r = run_motiond({"--clock", "real"}, 1500);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SIGTERM"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("shutdown -> finished"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("summary"), std::string::npos) << r.output;
}

TEST(MotiondCli, UnknownFlagPrintsUsageAndExitsTwo) {
  const ProcessResult r = run_motiond({"--no-such-flag"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--config"), std::string::npos) << "usage lists the flags";
}

TEST(MotiondCli, PrintedDefaultLoadsBackToTheSameConfiguration) {
  const ProcessResult r = run_motiond({"--print-default-config"});
  ASSERT_EQ(r.exit_code, 0);
  const auto printed = motion::config::load_string(r.output, "printed");
  EXPECT_EQ(motion::config::config_hash(printed), motion::config::config_hash(motion::config::load_embedded_default()));
}

TEST(MotiondCli, CheckConfigAcceptsTheDefaultAndRejectsABrokenFile) {
  const std::string good = temp_path("good.yaml");
  const std::string bad = temp_path("bad.yaml");
  {
    std::ofstream(good) << motion::config::embedded_default_yaml();
    std::string text(motion::config::embedded_default_yaml());
    const auto at = text.find("period_us: 1000");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 15, "period_us: .nan");
    std::ofstream(bad) << text;
  }
  EXPECT_EQ(run_motiond({"--check-config", good}).exit_code, 0);
  const ProcessResult r = run_motiond({"--check-config", bad});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(bad + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("period_us"), std::string::npos) << r.output;
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(MotiondCli, MalformedConfigNeverStartsTheLoop) {
  const std::string bad = temp_path("malformed.yaml");
  std::ofstream(bad) << "rt: {period_us: [1, 2\n";
  const ProcessResult r = run_motiond({"--config", bad, "--duration", "1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.output.find("motiond running"), std::string::npos) << r.output;
  std::filesystem::remove(bad);
}

}  // namespace
