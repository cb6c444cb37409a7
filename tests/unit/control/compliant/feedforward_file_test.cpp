// The learned feedforward file: a save/load round trip gives back the same doubles, and a file
// for another robot, another axis order or another period is refused with file:line:column.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "control/io/feedforward_file.hpp"
#include "control/models/model_error.hpp"

namespace motion::control {
namespace {

LearnedFeedforward sample() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  LearnedFeedforward f;
  f.robot = "gantry_xyz";
  f.axes = {"x", "y", "z"};
  f.period_ns = 4000000;
  f.robot_level = PreviewFilter::identity(3, 0, 30);
  f.end_effector = PreviewFilter::identity(3, 10, 20);
  for (auto* filter : {&f.robot_level, &f.end_effector}) {
    for (auto& k : filter->gain) k = k.unaryExpr([&](double) { return n(rng) / 7.0; });
  }
  for (int i = 0; i < 6; ++i) f.tool.rest[i] = n(rng) * 1e-4;
  f.tool.acceleration_gain = f.tool.acceleration_gain.unaryExpr([&](double) { return n(rng) * 1e-4; });
  f.sensor_compliance_m_n = Vec3(2.5e-5, 2.5e-5, 2.6e-5);
  f.tool.span = 7;
  return f;
}

FeedforwardExpectation expectation() { return {"gantry_xyz", {"x", "y", "z"}, 4000000}; }

std::string saved_text(const LearnedFeedforward& f = sample()) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "motiond_feedforward_test.yaml";
  save_feedforward(path.string(), f);
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::filesystem::remove(path);
  return s.str();
}

TEST(FeedforwardFile, RoundTripGivesBackTheSameNumbers) {
  const LearnedFeedforward original = sample();
  const LearnedFeedforward back = load_feedforward_string(saved_text(), "ff.yaml", expectation());
  EXPECT_EQ(back.robot, original.robot);
  EXPECT_EQ(back.axes, original.axes);
  EXPECT_EQ(back.period_ns, original.period_ns);
  EXPECT_EQ(back.sensor_compliance_m_n, original.sensor_compliance_m_n);
  EXPECT_EQ(back.tool.span, original.tool.span);
  EXPECT_EQ(back.tool.rest, original.tool.rest);
  EXPECT_EQ(back.tool.acceleration_gain, original.tool.acceleration_gain);
  for (auto [a, b] : {std::pair{&back.robot_level, &original.robot_level}, std::pair{&back.end_effector, &original.end_effector}}) {
    EXPECT_EQ(a->past, b->past);
    EXPECT_EQ(a->future, b->future);
    ASSERT_EQ(a->gain.size(), b->gain.size());
    for (std::size_t i = 0; i < a->gain.size(); ++i) EXPECT_EQ(a->gain[i], b->gain[i]);
  }
}

/// The message of the error a load throws, or "" if it does not.
std::string refusal(const std::string& text, const FeedforwardExpectation& e) {
  try {
    load_feedforward_string(text, "ff.yaml", e);
  } catch (const ModelError& err) {
    return err.what();
  }
  return "";
}

TEST(FeedforwardFile, RefusesAnotherRobotAxisOrderOrPeriod) {
  const std::string text = saved_text();
  FeedforwardExpectation other = expectation();
  other.robot = "ur5";
  EXPECT_NE(refusal(text, other).find("robot: learned for 'gantry_xyz', but the group drives 'ur5'"), std::string::npos)
      << refusal(text, other);
  other = expectation();
  other.axes = {"y", "x", "z"};
  EXPECT_NE(refusal(text, other).find("axes: learned for [x, y, z], but the group's axes are [y, x, z]"), std::string::npos);
  other = expectation();
  other.period_ns = 1000000;
  const std::string period = refusal(text, other);
  EXPECT_NE(period.find("period_ns: learned at 4000000 ns, but the group runs at 1000000 ns"), std::string::npos);
  // Every refusal names the file, line and column of the offending entry.
  const auto before = text.begin() + static_cast<std::ptrdiff_t>(text.find("period_ns:"));
  const auto line = std::count(text.begin(), before, '\n') + 1;
  EXPECT_EQ(period.rfind("ff.yaml:" + std::to_string(line) + ":", 0), 0u) << period;
}

TEST(FeedforwardFile, RefusesAMalformedFilter) {
  LearnedFeedforward short_filter = sample();
  short_filter.robot_level.gain.pop_back();  // 29 matrices for past + future = 30
  const std::string why = refusal(saved_text(short_filter), expectation());
  EXPECT_NE(why.find("robot_level.gain: expected past + future = 30 matrices"), std::string::npos) << why;
  EXPECT_NE(refusal("format: something-else\n", expectation()).find("format: expected 'motiond-learned-feedforward'"),
            std::string::npos);
  EXPECT_NE(refusal(saved_text() + "extra: 1\n", expectation()).find("unknown key 'extra'"), std::string::npos);
}

TEST(FeedforwardFile, ReportsAMissingFile) {
  EXPECT_THROW(load_feedforward("/nonexistent/ff.yaml", expectation()), ModelError);
}

}  // namespace
}  // namespace motion::control
