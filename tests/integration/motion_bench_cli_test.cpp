// motion-bench as its users drive it: Google Benchmark's output flags, colour only on a
// terminal, and the table of ours against KDL's computed from the same run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"
#include "tests/support/text.hpp"

namespace {

struct BenchRun {
  int exit_code = -1;
  std::string out, err;
};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_bench_" + name)).string();
}

/// motion-bench on the RNEA pair only, briefly, with stdout and stderr into files (so stdout
/// is not a terminal, as in a pipe).
BenchRun run_bench(const std::vector<std::string>& extra) {
  const std::string out = temp_path("out"), err = temp_path("err");
  std::string cmd = std::string("'") + MOTION_BENCH_PATH + "' '--benchmark_filter=^BM_(Kdl)?Rnea$' --benchmark_min_time=0.001";
  for (const std::string& a : extra) cmd += " '" + a + "'";
  cmd += " >'" + out + "' 2>'" + err + "'";
  const motion::test::ProcessResult r = motion::test::run_process("/bin/sh", {"-c", cmd});
  BenchRun run{r.exit_code, motion::test::read_all(out), motion::test::read_all(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return run;
}

/// The table's RNEA row: ours and KDL's CPU medians and the ratio printed for them.
struct Row {
  double ours_ns = 0.0, kdl_ns = 0.0, ratio = 0.0;
  bool found = false;
};

Row rnea_row(const std::string& text) {
  static const std::regex row(R"(RNEA \(KDL ChainIdSolver_RNE\)\s+([0-9.]+)\s+([0-9.]+)\s+[0-9.]+\s+[0-9.]+\s+([0-9.]+)x)");
  std::smatch m;
  if (!std::regex_search(text, m, row)) return {};
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), true};
}

TEST(MotionBench, PipedConsoleOutputHasNoColourAndEndsWithTheRatioOfThisRun) {
  const BenchRun r = run_bench({"--benchmark_repetitions=3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "colour codes in a pipe";
  EXPECT_NE(r.out.find("BM_Rnea_median"), std::string::npos) << r.out;
  const Row row = rnea_row(r.out);
  ASSERT_TRUE(row.found) << r.out;
  // The ratio is the quotient of the two medians printed beside it, not a figure from elsewhere.
  EXPECT_NEAR(row.ratio, row.kdl_ns / row.ours_ns, 0.01 + 0.01 * row.ratio);
}

TEST(MotionBench, ColourWhenAskedFor) {
  const BenchRun r = run_bench({"--benchmark_repetitions=1", "--benchmark_color=true"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\x1b["), std::string::npos);
}

TEST(MotionBench, JsonFormatKeepsStdoutJsonAndTheTableOnStderr) {
  const BenchRun r = run_bench({"--benchmark_format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // throws, failing the test, on anything else
  std::vector<std::string> names;
  for (const auto& b : j.at("benchmarks")) {
    names.push_back(b.at("name"));
    EXPECT_EQ(b.at("run_type"), "aggregate");  // the default: aggregates only
    EXPECT_EQ(b.at("repetitions").get<int>(), 9);
  }
  EXPECT_NE(std::find(names.begin(), names.end(), "BM_KdlRnea_median"), names.end());
  EXPECT_TRUE(rnea_row(r.err).found) << r.err;
}

TEST(MotionBench, CommandLineFlagsOverrideTheDefaults) {
  const BenchRun r = run_bench({"--benchmark_format=json", "--benchmark_repetitions=2",
                           "--benchmark_report_aggregates_only=false"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int iterations = 0;
  for (const auto& b : j.at("benchmarks")) {
    EXPECT_EQ(b.at("repetitions").get<int>(), 2);
    if (b.at("run_type") == "iteration") ++iterations;
  }
  EXPECT_EQ(iterations, 4);  // two benchmarks, two repetitions each
}

TEST(MotionBench, CsvFormatIsCsv) {
  const BenchRun r = run_bench({"--benchmark_format=csv", "--benchmark_repetitions=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("name,iterations,real_time,cpu_time,time_unit", 0), 0U) << r.out;
  EXPECT_NE(r.out.find("\"BM_Rnea\","), std::string::npos) << r.out;
  EXPECT_FALSE(rnea_row(r.out).found);
  EXPECT_TRUE(rnea_row(r.err).found) << r.err;
}

TEST(MotionBench, BenchmarkOutWritesTheFileBesideTheConsole) {
  const std::string file = temp_path("file.json");
  const BenchRun r = run_bench({"--benchmark_repetitions=1", "--benchmark_out=" + file, "--benchmark_out_format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(motion::test::read_all(file));
  EXPECT_EQ(j.at("benchmarks").size(), 2U);
  EXPECT_TRUE(rnea_row(r.out).found) << r.out;
  std::filesystem::remove(file);
}

TEST(MotionBench, RefusesAnUnknownFormat) {
  const BenchRun r = run_bench({"--benchmark_format=xml"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--benchmark_format 'xml'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("BM_Rnea"), std::string::npos) << "ran despite the bad flag";
}

TEST(MotionBench, RefusesAnUnknownOutFormat) {
  const BenchRun r = run_bench({"--benchmark_out=/dev/null", "--benchmark_out_format=yaml"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--benchmark_out_format 'yaml'"), std::string::npos) << r.err;
}

}  // namespace
