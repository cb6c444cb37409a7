// A plant touching an environment: the contact enters as J_vᵀ F, and the arm with its
// surfaces keeps or loses energy as the surfaces' springs, dampers and friction say.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "control/kinematics/serial_kinematics.hpp"
#include "control/models/two_link_chain.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/contact_plant.hpp"

namespace motion::control {
namespace {

// The 2-link arm moves in the x–y plane with gravity along −y; its tool is the end of link 2.
std::unique_ptr<SerialKinematics> tip() {
  SerialKinematicsConfig c;
  c.task_dim = 3;
  c.tool.translation() = Vec3(0.5, 0.0, 0.0);
  return std::make_unique<SerialKinematics>(two_link_chain(), c);
}

std::unique_ptr<Plant> arm() { return std::make_unique<ChainPlant>(two_link_chain(), JointFriction{}); }

/// A floor (normal +y) at height `y_m`.
Environment floor_at(double y_m, double damping, double friction) {
  ContactPlaneParams p;
  p.point_m = Vec3(0.0, y_m, 0.0);
  p.normal = Vec3::UnitY();
  p.stiffness_n_m = 2e4;
  p.damping_n_s_m = damping;
  p.friction_coefficient = friction;
  Environment e;
  e.add(p);
  return e;
}

JointVector pose(double q1, double q2) {
  JointVector q(2);
  q << q1, q2;
  return q;
}

TEST(ContactPlant, TheContactForceEntersTheJointsAsJacobianTransposeForce) {
  const JointVector q = pose(-0.3, -0.5), qd = pose(0.4, -0.2);
  auto kin = tip();
  TaskPose p;
  TaskJacobian j;
  kin->forward(q, p);
  kin->jacobian(q, j);
  const Vec3 v = j * qd;
  // A floor 3 mm above the tool, so the tool starts inside it.
  const Environment env = floor_at(p.position_m.y() + 0.003, 40.0, 0.3);
  const Vec3 force = env.contact(p.position_m, v).force_n;
  ASSERT_GT(force.norm(), 1.0);

  const double dt = 1e-4;
  ContactPlant touching(arm(), tip(), env, dt);
  touching.reset(q, qd);
  EXPECT_LT((touching.contact().force_n - force).norm(), 1e-12);
  ChainPlant bare(two_link_chain(), JointFriction{});
  bare.reset(q, qd);
  const JointVector tau = pose(5.0, -2.0);
  touching.step(dt, tau);
  bare.step(dt, tau + j.transpose() * force);
  EXPECT_LT((touching.position() - bare.position()).norm(), 1e-15);
  EXPECT_LT((touching.velocity() - bare.velocity()).norm(), 1e-13);
}

TEST(ContactPlant, LongStepsAreCutToTheMaximumStep) {
  const JointVector q = pose(-0.3, -0.5), qd = pose(0.0, 0.0);
  auto kin = tip();
  TaskPose p;
  kin->forward(q, p);
  const Environment env = floor_at(p.position_m.y() + 0.002, 40.0, 0.3);
  ContactPlant one(arm(), tip(), env, 1e-4), ten(arm(), tip(), env, 1e-4);
  one.reset(q, qd);
  ten.reset(q, qd);
  const JointVector tau = pose(0.0, 0.0);
  one.step(1e-3, tau);
  for (int k = 0; k < 10; ++k) ten.step(1e-4, tau);
  EXPECT_LT((one.position() - ten.position()).norm(), 1e-14);
}

double bounce_energy_change(double damping, double friction, double max_step_s, double* worst_rise) {
  // Drives off: the arm falls from rest onto a floor 5 cm below its tool and bounces.
  const JointVector q0 = pose(-0.3, -0.5);
  auto kin = tip();
  TaskPose p;
  kin->forward(q0, p);
  ContactPlant plant(arm(), tip(), floor_at(p.position_m.y() - 0.05, damping, friction), max_step_s);
  plant.reset(q0, JointVector::Zero(2));
  const double e0 = plant.energy();
  double previous = e0;
  *worst_rise = 0.0;
  bool touched = false;
  for (int k = 0; k < 600; ++k) {
    plant.step(1e-3, JointVector::Zero(2));
    touched = touched || plant.contact().in_contact();
    *worst_rise = std::max(*worst_rise, plant.energy() - previous);
    previous = plant.energy();
  }
  EXPECT_TRUE(touched);
  return (plant.energy() - e0) / std::abs(e0);
}

TEST(ContactPlant, AnElasticFloorKeepsTheEnergyAndALossyOneTakesIt) {
  double rise = 0.0;
  // Elastic: the only error is the contact force held over each step, first order in the step:
  // small, and halved with the step.
  const double coarse = bounce_energy_change(0.0, 0.0, 1e-4, &rise);
  const double fine = bounce_energy_change(0.0, 0.0, 0.5e-4, &rise);
  EXPECT_LT(std::abs(coarse), 1e-2);
  EXPECT_NEAR(coarse / fine, 2.0, 0.2);
  // Damped and with friction: energy only leaves.
  const double lost = bounce_energy_change(200.0, 0.5, 1e-4, &rise);
  EXPECT_LT(lost, -0.01);
  EXPECT_LT(rise, 1e-4);
}

TEST(ContactPlant, RefusesAMissingPartOrAMismatch) {
  EXPECT_THROW(ContactPlant(nullptr, tip(), Environment{}), std::invalid_argument);
  EXPECT_THROW(ContactPlant(arm(), nullptr, Environment{}), std::invalid_argument);
  EXPECT_THROW(ContactPlant(arm(), tip(), Environment{}, 0.0), std::invalid_argument);
  SerialKinematicsConfig c;
  c.task_dim = 3;
  ChainJointSpec one;
  one.name = "j";
  one.link_name = "l";
  one.link.mass_kg = 1.0;
  one.link.inertia_kgm2 = Mat3::Identity();
  auto single = std::make_unique<SerialKinematics>(ChainModel("one", {one}, Vec3::Zero()), c);
  EXPECT_THROW(ContactPlant(arm(), std::move(single), Environment{}), std::invalid_argument);
}

}  // namespace
}  // namespace motion::control
