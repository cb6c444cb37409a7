#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "control/io/urdf_loader.hpp"
#include "control/io/yaml_loader.hpp"
#include "control/models/model_error.hpp"
#include "control/models/rnea.hpp"

namespace motion::control {
namespace {

const std::string kDir = MOTION_ROBOTS_DIR;

void expect_same(const ChainModel& a, const ChainModel& b) {
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_LT((a.gravity() - b.gravity()).norm(), 1e-15);
  for (Eigen::Index i = 0; i < a.dof(); ++i) {
    SCOPED_TRACE(a.spec(i).name);
    EXPECT_EQ(a.spec(i).name, b.spec(i).name);
    EXPECT_EQ(a.spec(i).link_name, b.spec(i).link_name);
    EXPECT_EQ(a.type(i), b.type(i));
    // URDF stores the origin as a quaternion: its round trip costs a few ulps.
    EXPECT_LT((a.origin_rotation(i) - b.origin_rotation(i)).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((a.origin_translation(i) - b.origin_translation(i)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((a.axis(i) - b.axis(i)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_DOUBLE_EQ(a.mass(i), b.mass(i));
    EXPECT_LT((a.com(i) - b.com(i)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((a.inertia_com(i) - b.inertia_com(i)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_DOUBLE_EQ(a.armature(i), b.armature(i));
    EXPECT_DOUBLE_EQ(a.spec(i).effort_limit, b.spec(i).effort_limit);
  }
}

TEST(ChainLoaders, UrdfAndYamlGiveTheSameTwoLinkModel) {
  expect_same(load_urdf(kDir + "/two_link.urdf"), load_chain_yaml(kDir + "/two_link.yaml"));
}

TEST(ChainLoaders, UrdfAndYamlGiveTheSameSixAxisModelAndDynamics) {
  const ChainModel urdf = load_urdf(kDir + "/ur5.urdf");
  const ChainModel yaml = load_chain_yaml(kDir + "/ur5.yaml");
  expect_same(urdf, yaml);
  ChainData du(urdf), dy(yaml);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  JointVector q(6), qd(6), qdd(6), tu, ty;
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < 6; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      qdd[i] = u(rng);
    }
    rnea(urdf, du, q, qd, qdd, tu);
    rnea(yaml, dy, q, qd, qdd, ty);
    EXPECT_LT((tu - ty).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(ChainLoaders, ShippedSixAxisArmLoads) {
  const ChainModel ur5 = load_urdf(kDir + "/ur5.urdf");
  EXPECT_EQ(ur5.dof(), 6);
  EXPECT_EQ(ur5.spec(0).name, "shoulder_pan_joint");
  EXPECT_EQ(ur5.spec(5).link_name, "wrist_3_link");
}

std::string urdf_arm(const std::string& mass, const std::string& inertia, const std::string& axis,
                     const std::string& extra = "") {
  return R"(<robot name="arm"><link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz=")" + axis + R"("/><limit effort="10" velocity="1" lower="-1" upper="1"/></joint>
  <link name="l1"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value=")" + mass + R"("/>
    <inertia )" + inertia + R"(/></inertial></link>)" + extra + "</robot>";
}

const std::string kGoodInertia = R"(ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0")";

void expect_rejected(const std::function<void()>& load, const std::vector<std::string>& parts) {
  try {
    load();
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ChainLoaders, UrdfRejectsBadMassInertiaAndAxisNamingFileAndElement) {
  EXPECT_NO_THROW(load_urdf_string(urdf_arm("1", kGoodInertia, "0 0 1"), "arm.urdf"));
  expect_rejected([] { load_urdf_string(urdf_arm("0", kGoodInertia, "0 0 1"), "arm.urdf"); }, {"arm.urdf", "l1", "mass"});
  expect_rejected([] { load_urdf_string(urdf_arm("-2", kGoodInertia, "0 0 1"), "arm.urdf"); }, {"arm.urdf", "l1"});
  expect_rejected(
      [] {
        load_urdf_string(urdf_arm("1", R"(ixx="0.1" iyy="0.1" izz="0.1" ixy="0.5" ixz="0" iyz="0")", "0 0 1"), "arm.urdf");
      },
      {"arm.urdf", "l1", "positive definite"});
  expect_rejected([] { load_urdf_string(urdf_arm("1", kGoodInertia, "0 0 0"), "arm.urdf"); }, {"arm.urdf", "j1", "axis"});
}

TEST(ChainLoaders, UrdfLumpsFixedLinksIntoTheMovingLink) {
  // A 1 kg point-like payload on a fixed joint at (0.3, 0, 0) of l1, versus the same mass merged by hand.
  const std::string with_payload = urdf_arm("1", kGoodInertia, "0 0 1", R"(
    <joint name="mount" type="fixed"><parent link="l1"/><child link="payload"/><origin xyz="0.3 0 0" rpy="0 0 1.0"/></joint>
    <link name="payload"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>)");
  const ChainModel m = load_urdf_string(with_payload, "payload.urdf");
  ASSERT_EQ(m.dof(), 1);
  EXPECT_DOUBLE_EQ(m.mass(0), 2.0);
  EXPECT_NEAR(m.com(0).x(), 0.2, 1e-15);
  // izz about the joint axis through the origin: 0.1 + 1·0.1² + 0.01 + 1·0.3² = 0.21.
  EXPECT_NEAR(m.inertia_origin(0)(2, 2), 0.21, 1e-15);
}

TEST(ChainLoaders, YamlRejectsBadInputWithFileLineAndElement) {
  const std::string good = R"(name: one
joints:
  - name: j1
    type: revolute
    axis: [0, 0, 1]
    link: {name: l1, mass: 1.0, com: [0.1, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
)";
  EXPECT_NO_THROW(load_chain_yaml_string(good, "one.yaml"));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expect_rejected([&] { load_chain_yaml_string(replaced("mass: 1.0", "mass: -1.0"), "one.yaml"); },
                  {"one.yaml:6:", "l1", "mass"});
  expect_rejected([&] { load_chain_yaml_string(replaced("ixx: 0.1", "ixx: -0.1"), "one.yaml"); },
                  {"one.yaml:6:", "l1", "positive definite"});
  expect_rejected([&] { load_chain_yaml_string(replaced("axis: [0, 0, 1]", "axis: [0, 0, 0]"), "one.yaml"); },
                  {"one.yaml:5:", "j1", "axis"});
  expect_rejected([&] { load_chain_yaml_string(replaced("type: revolute", "type: ball"), "one.yaml"); },
                  {"one.yaml:4:", "j1"});
  expect_rejected([&] { load_chain_yaml_string(replaced("mass: 1.0", "mass: .nan"), "one.yaml"); }, {"one.yaml", "finite"});
  expect_rejected([&] { load_chain_yaml_string(replaced("axis:", "axle:"), "one.yaml"); }, {"one.yaml", "axle"});
}

}  // namespace
}  // namespace motion::control
