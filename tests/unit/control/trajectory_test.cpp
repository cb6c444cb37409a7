#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/trajectory/synchronized_move.hpp"
#include "control/trajectory/planned_motion.hpp"
#include "control/trajectory/waypoint_path.hpp"

namespace motion::control {
namespace {

JointLimits make_limits(Eigen::Index n, double v, double a, double j) {
  JointLimits l;
  l.velocity = JointVector::Constant(n, v);
  l.acceleration = JointVector::Constant(n, a);
  l.jerk = JointVector::Constant(n, j);
  return l;
}

/// Samples densely; checks limits and, by differencing the samples, that the generator's own
/// derivatives are the derivatives of its position (so the limits are checked on the truth).
template <typename Trajectory>
void check_samples(const Trajectory& traj, double t0, double t1, const JointLimits& limits, bool jerk_limited,
                   const JointVector& start, const JointVector& goal) {
  const double slack = 1.0 + 1e-9;
  JointReference ref, prev;
  traj.sample(t0, ref);
  EXPECT_LT((ref.position - start).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(ref.velocity.cwiseAbs().maxCoeff(), 1e-12);
  const int steps = 20000;
  const double dt = (t1 - t0) / steps;
  for (int k = 1; k <= steps; ++k) {
    prev = ref;
    const double t = t0 + k * dt;
    traj.sample(t, ref);
    for (Eigen::Index i = 0; i < ref.position.size(); ++i) {
      ASSERT_LE(std::abs(ref.velocity[i]), limits.velocity[i] * slack) << "t=" << t;
      ASSERT_LE(std::abs(ref.acceleration[i]), limits.acceleration[i] * slack) << "t=" << t;
      // Mean velocity over the step lies between the sampled velocities' range ± O(a dt).
      const double mean_v = (ref.position[i] - prev.position[i]) / dt;
      ASSERT_NEAR(mean_v, 0.5 * (ref.velocity[i] + prev.velocity[i]), limits.acceleration[i] * dt);
      if (jerk_limited) {
        // Acceleration is continuous and changes at most j dt per step.
        ASSERT_LE(std::abs(ref.acceleration[i] - prev.acceleration[i]), limits.jerk[i] * dt * slack + 1e-12);
      }
    }
  }
  traj.sample(t1 + 1.0, ref);
  EXPECT_LT((ref.position - goal).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(ref.velocity.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Trajectories, TrapezoidRespectsLimitsAndSynchronisesAxes) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q0(3), q1(3);
    for (int i = 0; i < 3; ++i) {
      q0[i] = u(rng);
      q1[i] = u(rng);
    }
    JointLimits limits = make_limits(3, 1.5, 4.0, 50.0);
    limits.velocity[1] = 0.7;  // a slow axis sets the pace for all
    TrapezoidalTrajectory traj;
    ASSERT_EQ(traj.plan(q0, q1, limits), PlanStatus::kOk);
    check_samples(traj, 0.0, traj.duration(), limits, false, q0, q1);
    // No axis could arrive sooner alone than the group does, and the common profile is as fast as
    // the limits allow: the tightest axis reaches its acceleration limit.
    double slowest = 0.0;
    for (int i = 0; i < 3; ++i) {
      JointVector a(1), b(1);
      a[0] = q0[i];
      b[0] = q1[i];
      JointLimits single = make_limits(1, limits.velocity[i], limits.acceleration[i], limits.jerk[i]);
      TrapezoidalTrajectory alone;
      ASSERT_EQ(alone.plan(a, b, single), PlanStatus::kOk);
      slowest = std::max(slowest, alone.duration());
    }
    EXPECT_GE(traj.duration(), slowest - 1e-12);
    double tightest = 0.0;
    JointReference ref;
    traj.sample(1e-6, ref);
    for (int i = 0; i < 3; ++i) tightest = std::max(tightest, std::abs(ref.acceleration[i]) / limits.acceleration[i]);
    EXPECT_NEAR(tightest, 1.0, 1e-12);
  }
}

TEST(Trajectories, SCurveRespectsVelocityAccelerationAndJerk) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  // Long moves (cruise), short moves (no cruise), tiny moves (no constant-acceleration phase).
  for (const double scale : {1.0, 0.05, 0.001}) {
    for (int trial = 0; trial < 10; ++trial) {
      JointVector q0(2), q1(2);
      q0 << u(rng), u(rng);
      q1 = q0;
      q1[0] += scale * u(rng);
      q1[1] += scale * u(rng);
      const JointLimits limits = make_limits(2, 2.0, 5.0, 40.0);
      SCurveTrajectory traj;
      ASSERT_EQ(traj.plan(q0, q1, limits), PlanStatus::kOk);
      check_samples(traj, 0.0, traj.duration(), limits, true, q0, q1);
      JointVector jerk;
      for (double t = 0.0; t < traj.duration(); t += traj.duration() / 997.0) {
        traj.sample_jerk(t, jerk);
        ASSERT_LE(jerk.cwiseAbs().maxCoeff(), 40.0 * (1.0 + 1e-9));
      }
    }
  }
}

TEST(Trajectories, InvalidLimitsAreRejectedBeforeStart) {
  JointVector q0 = JointVector::Zero(2), q1 = JointVector::Ones(2);
  SCurveTrajectory s;
  EXPECT_EQ(s.plan(q0, q1, make_limits(2, 1.0, 0.0, 1.0)), PlanStatus::kInvalidLimits);
  EXPECT_EQ(s.plan(q0, q1, make_limits(2, 1.0, 1.0, -1.0)), PlanStatus::kInvalidLimits);
  TrapezoidalTrajectory t;
  EXPECT_EQ(t.plan(q0, q1, make_limits(2, std::nan(""), 1.0, 1.0)), PlanStatus::kInvalidLimits);
  q1[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(t.plan(q0, q1, make_limits(2, 1.0, 1.0, 1.0)), PlanStatus::kInvalidInput);
}

TEST(Trajectories, WaypointPathPassesItsPointsWithinLimitsOrIsRejected) {
  const JointLimits limits = make_limits(2, 2.0, 6.0, 60.0);
  JointVector p[4];
  for (auto& x : p) x.resize(2);
  p[0] << 0.0, 0.0;
  p[1] << 0.8, -0.4;
  p[2] << 1.2, 0.5;
  p[3] << 0.2, 0.0;
  const double times[4] = {0.0, 1.5, 3.0, 4.5};
  WaypointPath path;
  ASSERT_EQ(path.plan(p, times, 4, limits), PlanStatus::kOk);
  JointReference ref;
  for (int k = 0; k < 4; ++k) {
    path.sample(times[k], ref);
    EXPECT_LT((ref.position - p[k]).cwiseAbs().maxCoeff(), 1e-12);
  }
  check_samples(path, 0.0, 4.5, limits, true, p[0], p[3]);
  // The exact peaks the planner found are the sampled maxima (to the sampling resolution).
  double sampled = 0.0;
  for (double t = 0.0; t <= 4.5; t += 1e-4) {
    path.sample(t, ref);
    sampled = std::max(sampled, std::abs(ref.velocity[0]));
  }
  EXPECT_NEAR(path.peak_velocity()[0], sampled, 1e-6);

  // The same points in a third of the time need three times the velocity: rejected.
  const double fast[4] = {0.0, 0.3, 0.6, 0.9};
  EXPECT_EQ(path.plan(p, fast, 4, limits), PlanStatus::kExceedsLimits);
  const double unordered[4] = {0.0, 2.0, 1.0, 3.0};
  EXPECT_EQ(path.plan(p, unordered, 4, limits), PlanStatus::kInvalidInput);
}

// Each shape through the one interface: within the limits, from start to goal, the same
// motion as its generator alone; a failed plan leaves the motion being followed as it was.
TEST(Trajectories, PlannedMotionKeepsEachShapesPromise) {
  const JointLimits limits = make_limits(2, 1.5, 4.0, 50.0);
  JointVector q0(2), q1(2);
  q0 << 0.2, -0.3;
  q1 << 1.4, 0.6;
  for (const MotionShape shape : {MotionShape::kQuintic, MotionShape::kTrapezoid, MotionShape::kSCurve}) {
    PlannedMotion m;
    ASSERT_EQ(m.plan_move(shape, q0, q1, limits), PlanStatus::kOk);
    EXPECT_EQ(m.shape(), shape);
    EXPECT_EQ(m.goal(), q1);
    check_samples(m, 0.0, m.duration(), limits, shape != MotionShape::kTrapezoid, q0, q1);
  }
  // The quintic is the shortest one within the limits, or longer when asked.
  PlannedMotion quintic;
  ASSERT_EQ(quintic.plan_move(MotionShape::kQuintic, q0, q1, limits), PlanStatus::kOk);
  EXPECT_DOUBLE_EQ(quintic.duration(), QuinticTrajectory::minimum_duration(q0, q1, limits.velocity, limits.acceleration, limits.jerk));
  ASSERT_EQ(quintic.plan_move(MotionShape::kQuintic, q0, q1, limits, 5.0), PlanStatus::kOk);
  EXPECT_DOUBLE_EQ(quintic.duration(), 5.0);
  // The time-optimal trapezoid is never slower than the quintic under the same v and a.
  PlannedMotion trapezoid;
  ASSERT_EQ(trapezoid.plan_move(MotionShape::kTrapezoid, q0, q1, limits), PlanStatus::kOk);
  ASSERT_EQ(quintic.plan_move(MotionShape::kQuintic, q0, q1, limits), PlanStatus::kOk);
  EXPECT_LE(trapezoid.duration(), quintic.duration());
}

TEST(Trajectories, PlannedMotionPathAndAFailedPlanLeavesTheCurrentOne) {
  const JointLimits limits = make_limits(2, 2.0, 6.0, 60.0);
  JointVector p[3];
  for (auto& x : p) x.resize(2);
  p[0] << 0.0, 0.0;
  p[1] << 0.8, -0.4;
  p[2] << 1.2, 0.5;
  const double times[3] = {0.0, 1.5, 3.0};
  PlannedMotion m;
  ASSERT_EQ(m.plan_path(p, times, 3, limits), PlanStatus::kOk);
  EXPECT_EQ(m.shape(), MotionShape::kPath);
  EXPECT_DOUBLE_EQ(m.duration(), 3.0);
  EXPECT_EQ(m.goal(), p[2]);
  JointReference before, after;
  m.sample(1.5, before);
  EXPECT_LT((before.position - p[1]).cwiseAbs().maxCoeff(), 1e-12);
  const double fast[3] = {0.0, 0.1, 0.2};
  EXPECT_EQ(m.plan_path(p, fast, 3, limits), PlanStatus::kExceedsLimits);
  const double late_start[3] = {0.5, 1.5, 3.0};
  EXPECT_EQ(m.plan_path(p, late_start, 3, limits), PlanStatus::kInvalidInput);
  JointVector far(2);
  far << 1e3, 0.0;
  JointLimits bad = limits;
  bad.velocity[0] = 0.0;
  EXPECT_EQ(m.plan_move(MotionShape::kQuintic, p[0], far, bad), PlanStatus::kInvalidLimits);
  m.sample(1.5, after);
  EXPECT_EQ(m.shape(), MotionShape::kPath);
  EXPECT_EQ(after.position, before.position) << "the path being followed is untouched";
  EXPECT_DOUBLE_EQ(m.duration(), 3.0);
}

}  // namespace
}  // namespace motion::control
