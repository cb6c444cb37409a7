#include <gtest/gtest.h>

#include "chain_fixtures.hpp"
#include "control/estimation/filtered_difference.hpp"
#include "control/estimation/velocity_observer.hpp"
#include "control/io/urdf_loader.hpp"
#include "control/laws/adaptive_ctc.hpp"
#include "control/laws/computed_torque.hpp"
#include "control/laws/pid.hpp"
#include "control/laws/robust_ctc.hpp"
#include "control/laws/two_link_regressor.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/models/coriolis.hpp"
#include "control/models/crba.hpp"
#include "control/models/gravity.hpp"
#include "control/models/kinematics.hpp"
#include "control/models/rnea.hpp"
#include "control/plants/chain_plant.hpp"
#include "control/plants/rigid_plant.hpp"
#include "control/trajectory/synchronized_move.hpp"
#include "control/trajectory/waypoint_path.hpp"
#include "tests/support/alloc_trap.hpp"

namespace motion::control {
namespace {

constexpr int kCycles = 2000;

TEST(ZeroAllocation, TheTrapSeesAHeapAllocation) {
  // Guards the zero counts below against a trap that counts nothing.
  std::uint64_t counted = 0;
  {
    motion::test::AllocTrapScope trap;
    Eigen::MatrixXd heap(16, 16);
    heap.setZero();
    EXPECT_EQ(heap(3, 3), 0.0);
    counted = motion::test::alloc_trap_count();
  }
  EXPECT_GT(counted, 0U);
}

TEST(ZeroAllocation, EveryChainAlgorithm) {
  const ChainModel model = load_urdf(std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf");
  ChainData data(model);
  ForwardDynamics fd(model);
  ChainDynamics dyn(model);
  ChainPlant plant(model, JointFriction{});
  plant.reset(JointVector::Zero(6), JointVector::Zero(6));
  std::mt19937_64 rng(1);
  const JointVector q = test::random_vector(rng, 6, 2.0), qd = test::random_vector(rng, 6, 2.0);
  const JointVector qdd = test::random_vector(rng, 6, 2.0);
  JointVector tau(6), g(6), out(6);
  JointMatrix m(6, 6), c(6, 6);
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints> j(6, 6);
  double sink = 0.0;
  motion::test::AllocTrapScope trap;
  for (int k = 0; k < kCycles; ++k) {
    rnea(model, data, q, qd, qdd, tau);
    gravity_torque(model, data, q, g);
    crba(model, data, q, m);
    coriolis_matrix(model, data, q, qd, c);
    fd.compute(model, data, q, qd, tau, out);
    forward_kinematics(model, q, data);
    jacobian(model, data, Vec3::Zero(), j);
    sink += tip_pose(model, data).translation().x();
    dyn.inverse_dynamics(q, qd, qdd, tau);
    dyn.forward_dynamics(q, qd, tau, out);
    dyn.mass_matrix(q, m);
    dyn.coriolis_matrix(q, qd, c);
    dyn.gravity(q, g);
    sink += dyn.energy(q, qd);
    plant.step(1e-3, tau);
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
  (void)sink;
}

TEST(ZeroAllocation, EveryLawEstimatorAndGenerator) {
  TwoLinkArm arm;
  ChainDynamics chain(two_link_chain());
  RigidPlant plant(chain, JointFriction{});
  plant.reset(JointVector::Zero(2), JointVector::Zero(2));

  const JointVector limit = JointVector::Constant(2, 50.0);
  PidConfig pid_config;
  pid_config.torque_limit_nm = limit;
  pid_config.axis[0] = {100.0, 20.0, 10.0, 0.0, 1.0, 0.5};
  pid_config.axis[1] = pid_config.axis[0];
  pid_config.acceleration_feedforward = true;
  pid_config.friction.enabled = true;
  PidController pid(2, pid_config, &chain);

  CtcConfig ctc_config;
  ctc_config.torque_limit_nm = limit;
  ctc_config.friction.enabled = true;
  ctc_config.friction.friction.joint[0] = {1.0, 1.5, 0.1, 0.2, 0.01};
  ComputedTorqueController ctc(chain, ctc_config);

  ExtendedRegressorConfig ext_config;
  ext_config.coupling_source[1] = 0;
  ExtendedRegressor extended(chain, ext_config);
  TwoLinkRegressor full(TwoLinkParams{});
  RobustCtcConfig robust_config;
  robust_config.torque_limit_nm = limit;
  RobustCtcController robust(extended, robust_config);
  AdaptiveCtcConfig adaptive_config;
  adaptive_config.torque_limit_nm = limit;
  adaptive_config.adaptation_gain = ParamVector::Constant(extended.parameters(), 1.0);
  AdaptiveCtcController adaptive(extended, adaptive_config);
  AdaptiveCtcConfig full_config = adaptive_config;
  full_config.adaptation_gain = ParamVector::Constant(6, 0.1);
  AdaptiveCtcController adaptive_full(full, full_config);
  Controller* laws[] = {&pid, &ctc, &robust, &adaptive, &adaptive_full};

  FilteredDifference difference(2, 100.0, 1e-3);
  VelocityObserver observer(arm, VelocityObserverConfig{}, 1e-3);
  JointLimits limits;
  limits.velocity = JointVector::Constant(2, 2.0);
  limits.acceleration = JointVector::Constant(2, 5.0);
  limits.jerk = JointVector::Constant(2, 50.0);
  SCurveTrajectory scurve;
  TrapezoidalTrajectory trapezoid;
  WaypointPath path;
  JointVector points[3] = {JointVector::Zero(2), JointVector::Constant(2, 0.5), JointVector::Zero(2)};
  const double times[3] = {0.0, 2.0, 4.0};

  JointReference ref;
  ref.resize(2);
  JointState state;
  state.resize(2);
  JointVector tau = JointVector::Zero(2), jerk(2);
  motion::test::AllocTrapScope trap;
  (void)scurve.plan(JointVector::Zero(2), JointVector::Constant(2, 1.0), limits);
  (void)trapezoid.plan(JointVector::Zero(2), JointVector::Constant(2, 1.0), limits);
  (void)path.plan(points, times, 3, limits);
  for (int k = 0; k < kCycles; ++k) {
    const double t = k * 1e-3;
    scurve.sample(t, ref);
    scurve.sample_jerk(t, jerk);
    trapezoid.sample(t, ref);
    path.sample(t, ref);
    path.sample_jerk(t, jerk);
    difference.update(plant.position());
    observer.update(plant.position(), tau);
    state.position = observer.position();
    state.velocity = observer.velocity();
    for (Controller* law : laws) (void)law->update(ref, state, 1e-3, tau);
    plant.step(1e-3, tau);
  }
  EXPECT_EQ(trap.count_at_end(), 0U);
}

}  // namespace
}  // namespace motion::control
