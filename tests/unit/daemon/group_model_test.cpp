// A group's laws read their own robot file (`model:`), apart from the plant's: the model they
// get is that file's, the friction they feed forward is that file's, and a file that does not
// fit the plant (joint count, names, types, kind) or a group that is not one bus's axes is
// refused at the group's `model` key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/loader.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/models/chain_dynamics.hpp"
#include "daemon/assembly/group_model.hpp"
#include "daemon/assembly/kinematics_factory.hpp"
#include "daemon/assembly/law_factory.hpp"
#include "daemon/assembly/plant_factory.hpp"
#include "tests/unit/config/config_test_support.hpp"
#include "tests/unit/daemon/config_check_errors.hpp"

namespace motion::daemon {
namespace {

using config::test::locate_after;
using config::test::read_text;
using config::test::replace_once;

// Named inside config/examples, so the example's relative robot paths resolve as they do there.
const std::string kName = MOTION_CONFIG_SOURCE_DIR "/examples/t.yaml";
const std::string kRobots = MOTION_CONFIG_SOURCE_DIR "/robots/";

// The UR5 example made a machine apart from its model: the plant is the loaded arm, the laws
// hold the data sheet's model.
std::string example() {
  const std::string text = read_text(MOTION_CONFIG_SOURCE_DIR "/examples/ur5_ctc.yaml");
  return replace_once(replace_once(text, "robot: ../robots/ur5.urdf", "robot: ../robots/ur5_loaded.urdf"), "    law: ctc\n",
                      "    law: ctc\n    model: ../robots/ur5.urdf\n");
}

config::Config load(const std::string& yaml) { return config::load_string(yaml, kName, config_checks()); }

std::vector<config::ConfigError> errors_of(const std::string& yaml) { return test::config_errors(yaml, kName); }

/// `yaml` with the group's model replaced by `file` (an absolute path or one relative to examples/).
std::string with_model(const std::string& file) {
  return replace_once(example(), "model: ../robots/ur5.urdf", "model: " + file);
}

/// ur5.urdf with one edit, written to a file of its own; returns the path.
std::string edited_ur5(const std::string& from, const std::string& to, const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / ("motion_group_model_" + name + ".urdf")).string();
  std::ofstream(path) << replace_once(read_text(kRobots + "ur5.urdf"), from, to);
  return path;
}

control::JointVector gravity_of(control::DynamicsModel& model, const control::JointVector& q) {
  control::JointVector g(q.size());
  model.gravity(q, g);
  return g;
}

control::JointVector pose() {
  control::JointVector q(6);
  q << 0.3, -0.8, 0.9, -0.4, 0.5, 0.2;
  return q;
}

void expect_refused_at_model(const std::string& yaml, const std::string& words) {
  const auto errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 1u) << config::test::dump(errors);
  EXPECT_EQ(errors[0].file, kName);
  EXPECT_EQ(errors[0].key, "groups[0].model");
  EXPECT_EQ(errors[0].line, locate_after(yaml, "model: ").line);
  EXPECT_EQ(errors[0].column, locate_after(yaml, "model: ").column);
  EXPECT_NE(errors[0].reason.find(words), std::string::npos) << errors[0].reason;
}

TEST(GroupModel, TheLawsGetTheirOwnFileNotThePlants) {
  const config::Config c = load(example());
  ASSERT_EQ(c.buses[0].robot, "../robots/ur5_loaded.urdf");
  auto model = group_model(c, c.groups[0]);
  ASSERT_NE(model, nullptr);
  control::ChainDynamics nominal(control::load_urdf(kRobots + "ur5.urdf"));
  auto plant_model = make_model(c, c.buses[0]);
  const control::JointVector q = pose();
  const control::JointVector g = gravity_of(*model, q);
  EXPECT_LT((g - gravity_of(nominal, q)).norm(), 1e-12 * gravity_of(nominal, q).norm());
  // The plant is heavier and carries a payload: its gravity differs by several N m.
  EXPECT_GT((gravity_of(*plant_model, q) - g).norm(), 1.0);
}

TEST(GroupModel, WithoutAModelTheLawsTakeTheBussRobot) {
  const config::Config c = load(replace_once(example(), "    model: ../robots/ur5.urdf\n", ""));
  EXPECT_TRUE(c.groups[0].model.empty());
  EXPECT_EQ(model_file(c, c.groups[0]), c.buses[0].robot);
  auto model = group_model(c, c.groups[0]);
  auto plant_model = make_model(c, c.buses[0]);
  const control::JointVector q = pose();
  EXPECT_LT((gravity_of(*model, q) - gravity_of(*plant_model, q)).norm(), 1e-12 * gravity_of(*plant_model, q).norm());
}

TEST(GroupModel, TheKinematicsAreTheModelsFile) {
  // A model whose forearm is 5 cm longer: the tool point the group reports moves with it.
  const std::string longer = edited_ur5("xyz=\"0 -0.1197 0.425\"", "xyz=\"0 -0.1197 0.475\"", "forearm");
  ASSERT_NE(read_text(longer), read_text(kRobots + "ur5.urdf")) << "the edit must change the file";
  const config::Config nominal = load(example());
  const config::Config stretched = load(with_model(longer));
  auto a = group_kinematics(nominal, nominal.groups[0]);
  auto b = group_kinematics(stretched, stretched.groups[0]);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  control::TaskPose pa, pb;
  a->forward(pose(), pa);
  b->forward(pose(), pb);
  EXPECT_GT((pa.position_m - pb.position_m).norm(), 0.01);
}

TEST(GroupModel, FrictionFeedforwardTakesTheModelsFriction) {
  // ur5_loaded.urdf states each joint's <dynamics>; as the model it is what the law knows.
  const std::string swapped = replace_once(with_model("../robots/ur5_loaded.urdf"), "robot: ../robots/ur5_loaded.urdf",
                                          "robot: ../robots/ur5.urdf");
  const config::Config c = load(swapped);
  ASSERT_TRUE(c.groups[0].friction_feedforward);
  const control::ChainModel file = control::load_urdf(kRobots + "ur5_loaded.urdf");
  const LawInputs in = law_inputs(c, c.groups[0]);
  for (Eigen::Index i = 0; i < file.dof(); ++i) {
    EXPECT_EQ(in.friction.friction.joint[i].coulomb_nm, file.spec(i).friction.coulomb_nm) << i;
    EXPECT_EQ(in.friction.friction.joint[i].viscous_nm_s, file.spec(i).friction.viscous_nm_s) << i;
    EXPECT_NE(in.friction.friction.joint[i].coulomb_nm, c.axes[static_cast<std::size_t>(i)].friction.coulomb_nm) << i;
  }
  // Without a model of its own the feedforward takes the axes' friction.
  const config::Config own = load(replace_once(example(), "    model: ../robots/ur5.urdf\n", ""));
  const LawInputs axes = law_inputs(own, own.groups[0]);
  EXPECT_EQ(axes.friction.friction.joint[0].coulomb_nm, own.axes[0].friction.coulomb_nm);
}

TEST(GroupModel, AModelWithAnotherJointNameIsRefused) {
  const std::string path = edited_ur5("<joint name=\"elbow_joint\"", "<joint name=\"elbow\"", "renamed");
  expect_refused_at_model(with_model(path), "joint 3 is 'elbow' (revolute)");
}

TEST(GroupModel, AModelWithAnotherJointTypeIsRefused) {
  const std::string path = edited_ur5("<joint name=\"wrist_2_joint\" type=\"revolute\"",
                                      "<joint name=\"wrist_2_joint\" type=\"prismatic\"", "prismatic");
  expect_refused_at_model(with_model(path), "'wrist_2_joint' (prismatic)");
}

TEST(GroupModel, AModelWithAnotherJointCountIsRefused) {
  expect_refused_at_model(with_model("../robots/two_link.urdf"), "has 2 joints; the group has 6 axes");
}

TEST(GroupModel, AModelThatDoesNotLoadIsRefusedAtItsKey) {
  expect_refused_at_model(with_model("../robots/no_such_robot.urdf"), "no_such_robot.urdf");
}

TEST(GroupModel, AGroupThatIsNotOneBussAxesCannotHaveAModel) {
  const std::string yaml = replace_once(example(), "    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]\n    law",
                                        "    axes: [shoulder_lift, shoulder_pan, elbow, wrist_1, wrist_2, wrist_3]\n    law");
  const auto errors = errors_of(yaml);
  const auto it = std::find_if(errors.begin(), errors.end(), [](const auto& e) { return e.key == "groups[0].model"; });
  ASSERT_NE(it, errors.end()) << config::test::dump(errors);
  EXPECT_NE(it->reason.find("exactly one bus's axes"), std::string::npos) << it->reason;
}

TEST(GroupModel, ADeltaPlantNeedsADeltaModel) {
  const std::string delta = read_text(MOTION_CONFIG_SOURCE_DIR "/examples/delta_circle.yaml");
  const std::string yaml = replace_once(delta, "    law: ctc\n", "    law: ctc\n    model: ../robots/ur5.urdf\n");
  expect_refused_at_model(yaml, "URDF");
  // Its own delta file is accepted and is what the laws read.
  const config::Config c = load(replace_once(delta, "    law: ctc\n", "    law: ctc\n    model: ../robots/delta3.yaml\n"));
  EXPECT_EQ(model_file(c, c.groups[0]), "../robots/delta3.yaml");
  EXPECT_NE(group_model(c, c.groups[0]), nullptr);
  EXPECT_NE(group_kinematics(c, c.groups[0]), nullptr);
}

}  // namespace
}  // namespace motion::daemon
