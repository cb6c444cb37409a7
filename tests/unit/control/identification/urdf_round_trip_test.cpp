// The URDF writer and loader: a chain written and read back is the same chain, friction
// included, and <dynamics> becomes the joint's friction.
#include <gtest/gtest.h>

#include <random>

#include "control/io/urdf_loader.hpp"
#include "control/io/urdf_writer.hpp"
#include "control/models/model_error.hpp"
#include "control/models/rnea.hpp"
#include "random_chain.hpp"

namespace motion::control {
namespace {

TEST(UrdfRoundTrip, AWrittenChainLoadsBackWithTheSameDynamicsAndFriction) {
  std::mt19937_64 rng(21);
  ident::JointTerms terms;
  terms.smoothing_rad_s = FrictionParams{}.smoothing_rad_s;
  ChainModel model = ident::test::random_chain(rng, 6, terms);
  // URDF carries no armature nor Stribeck term: give the chain none.
  std::vector<ChainJointSpec> specs;
  for (Eigen::Index i = 0; i < 6; ++i) {
    ChainJointSpec s = model.spec(i);
    s.armature_kgm2 = 0.0;
    s.friction.static_nm = s.friction.coulomb_nm;
    s.position_lower = -1.0 - static_cast<double>(i);
    s.position_upper = 2.0;
    s.effort_limit = 50.0;
    s.velocity_limit = 3.0;
    specs.push_back(s);
  }
  model = ChainModel("written", specs, Vec3(0.0, 0.0, -9.81));
  const ChainModel back = load_urdf_string(urdf_text(model, "a test chain"), "round trip");
  ASSERT_EQ(back.dof(), 6);
  ChainData a(model), b(back);
  for (int s = 0; s < 20; ++s) {
    const JointVector q = ident::test::random_joint_vector(rng, 6, 3.0);
    const JointVector qd = ident::test::random_joint_vector(rng, 6, 2.0);
    const JointVector qdd = ident::test::random_joint_vector(rng, 6, 5.0);
    JointVector ta, tb;
    rnea(model, a, q, qd, qdd, ta);
    rnea(back, b, q, qd, qdd, tb);
    EXPECT_LT((ta - tb).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + ta.cwiseAbs().maxCoeff()));
  }
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_EQ(back.spec(i).name, model.spec(i).name);
    EXPECT_EQ(back.type(i), model.type(i));
    EXPECT_DOUBLE_EQ(back.spec(i).friction.coulomb_nm, model.spec(i).friction.coulomb_nm);
    EXPECT_DOUBLE_EQ(back.spec(i).friction.viscous_nm_s, model.spec(i).friction.viscous_nm_s);
    EXPECT_DOUBLE_EQ(back.spec(i).position_lower, model.spec(i).position_lower);
    EXPECT_DOUBLE_EQ(back.spec(i).position_upper, model.spec(i).position_upper);
    EXPECT_DOUBLE_EQ(back.spec(i).friction.torque(0.7), model.spec(i).friction.torque(0.7));
  }
}

TEST(UrdfLoader, NegativeDynamicsAreRefusedNamingTheJoint) {
  const std::string xml = R"(<robot name="r"><link name="b"/>
    <joint name="j" type="continuous"><parent link="b"/><child link="l"/><axis xyz="0 0 1"/>
      <dynamics damping="-0.1" friction="0.2"/></joint>
    <link name="l"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>)";
  try {
    load_urdf_string(xml, "bad.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf: joint 'j'"), std::string::npos) << e.what();
  }
}

TEST(UrdfWriter, NamesWhatUrdfCannotHoldInItsComment) {
  std::mt19937_64 rng(2);
  const ChainModel model = ident::test::random_chain(rng, 2, ident::JointTerms{});  // armature and Stribeck set
  const std::string text = urdf_text(model, "header");
  EXPECT_NE(text.find("armature"), std::string::npos);
  EXPECT_NE(text.find("breakaway torque"), std::string::npos);
}

}  // namespace
}  // namespace motion::control
