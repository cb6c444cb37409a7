// motion-kin, the command-line check of a robot file's geometry: its answers agree with each
// other and with the library, and a question without an answer exits non-zero with the reason.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "control/io/delta3_loader.hpp"
#include "control/kinematics/delta3_kinematics.hpp"
#include "tests/support/subprocess.hpp"

namespace motion::control {
namespace {

const std::string kRobot = std::string(MOTION_ROBOTS_DIR) + "/delta3.yaml";

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  double x = 0.0;
  while (in >> x) out.push_back(x);
  return out;
}

test::ProcessResult kin(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"--robot", kRobot};
  all.insert(all.end(), args.begin(), args.end());
  return test::run_process(MOTION_KIN_PATH, all);
}

TEST(MotionKin, FkOfIkReturnsThePointAndJacobianIsTheLibrarys) {
  const test::ProcessResult ik = kin({"ik", "0.03", "-0.04", "-0.6"});
  ASSERT_EQ(ik.exit_code, 0) << ik.output;
  const std::vector<double> theta = numbers(ik.output);
  ASSERT_EQ(theta.size(), 3U) << ik.output;
  std::vector<std::string> args = {"fk"};
  for (double t : theta) args.push_back(std::to_string(t));
  const test::ProcessResult fk = kin(args);
  ASSERT_EQ(fk.exit_code, 0) << fk.output;
  const std::vector<double> p = numbers(fk.output);
  ASSERT_EQ(p.size(), 3U);
  // std::to_string keeps 6 decimals of each angle: ~1e-6 rad, under 1e-6 m at the platform.
  EXPECT_NEAR(p[0], 0.03, 2e-6);
  EXPECT_NEAR(p[1], -0.04, 2e-6);
  EXPECT_NEAR(p[2], -0.6, 2e-6);

  args[0] = "jacobian";
  const test::ProcessResult jac = kin(args);
  ASSERT_EQ(jac.exit_code, 0) << jac.output;
  const std::vector<double> j = numbers(jac.output);
  ASSERT_EQ(j.size(), 9U);
  Delta3Kinematics lib(load_delta3_robot(kRobot).geometry);
  JointVector q(3);
  q << std::stod(args[1]), std::stod(args[2]), std::stod(args[3]);
  TaskJacobian expected;
  ASSERT_EQ(lib.jacobian(q, expected), KinematicsStatus::kOk);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j[3 * r + c], expected(r, c), 1e-11) << r << "," << c;
  }
}

TEST(MotionKin, AnUnreachablePointExitsNonZeroWithTheReason) {
  const test::ProcessResult r = kin({"ik", "0", "0", "-2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("out of reach"), std::string::npos) << r.output;
  const test::ProcessResult f = kin({"fk", "2.2", "-2.64", "-2.74"});
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.output.find("out of reach"), std::string::npos) << f.output;
}

TEST(MotionKin, ABadRobotFileExitsWithItsError) {
  const test::ProcessResult r = test::run_process(MOTION_KIN_PATH, {"--robot", "/nonexistent.yaml", "ik", "0", "0", "-0.6"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent.yaml"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace motion::control
