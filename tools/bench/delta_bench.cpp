// The delta robots per control cycle: delta-3 IK + Jacobian + dynamics against the plain
// reference (tools/bench/delta3_reference.hpp, the same model written the textbook way), and the hexa's Newton–Raphson FK against
// Eigen's MINPACK port (tools/bench/hexa_minpack_fk.hpp) on the same six constraints from the same warm
// start. Each pair runs in the same process, repetitions randomly interleaved (main.cpp), and
// main.cpp's table prints both medians and their ratio.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "control/kinematics/delta3_kinematics.hpp"
#include "control/kinematics/hexa_kinematics.hpp"
#include "control/models/delta3_rigid_model.hpp"
#include "control/trajectory/cartesian_trajectory.hpp"
#include "tools/bench/delta3_reference.hpp"
#include "tools/bench/hexa_minpack_fk.hpp"

namespace motion::bench {
namespace {

using control::Vec3;
constexpr double kPi = 3.14159265358979323846;
constexpr int kPool = 256;

/// Desired platform motions on the report's circle (radius 0.1 m at z = −0.6 m, 1 rad/s),
/// with a vertical wobble so no two cycles are alike.
struct CirclePool {
  CirclePool() {
    for (int k = 0; k < kPool; ++k) {
      const double t = 2.0 * kPi * k / kPool;
      p.emplace_back(0.1 * std::sin(t), 0.1 * std::cos(t), -0.6 + 0.02 * std::sin(3 * t));
      pd.emplace_back(0.1 * std::cos(t), -0.1 * std::sin(t), 0.06 * std::cos(3 * t));
      pdd.emplace_back(-0.1 * std::sin(t), -0.1 * std::cos(t), -0.18 * std::sin(3 * t));
    }
  }
  std::vector<Vec3> p, pd, pdd;
};

/// What a cycle needs from the delta-3 for computed torque along a Cartesian path: the joint
/// reference (IK, J⁻¹ṗ, J⁻¹(p̈ − J̇θ̇)) and the feedforward torque of the rigid model (b).
struct Delta3Cycle {
  Delta3Cycle() : model(control::Delta3Geometry{}, control::Delta3Inertia{}) {}
  bool run(const Vec3& p, const Vec3& pd, const Vec3& pdd, Vec3& tau) const noexcept {
    control::Delta3Motion m;
    if (model.kinematics().inverse_motion(p, pd, pdd, m) != control::KinematicsStatus::kOk) return false;
    return model.inverse_dynamics_task(m, pdd, tau) == control::KinematicsStatus::kOk;
  }
  control::Delta3RigidModel model;
};

void BM_Delta3Cycle(benchmark::State& state) {
  const Delta3Cycle cycle;
  const CirclePool pool;
  Vec3 tau;
  int k = 0;
  for (auto _ : state) {
    if (!cycle.run(pool.p[k], pool.pd[k], pool.pdd[k], tau)) state.SkipWithError("delta3 cycle failed");
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPool;
  }
}
BENCHMARK(BM_Delta3Cycle);

/// The same through the generic interfaces a joint law sees: CartesianTrajectory::sample
/// (Kinematics::inverse, jacobian, jacobian_dot_times_qdot and two LU solves) and the model's
/// inverse_dynamics at the reference.
void BM_Delta3CycleGeneric(benchmark::State& state) {
  control::Delta3Kinematics kin{control::Delta3Geometry{}};
  control::Delta3RigidModel model(control::Delta3Geometry{}, control::Delta3Inertia{});
  const control::CartesianCurve circle =
      control::CartesianCurve::circle(Vec3(0.0, 0.0, -0.6), 0.1, Vec3(0.0, 0.0, -1.0), Vec3(0.0, 1.0, 0.0), 2.0 * kPi);
  control::ArcTimeLaw law;
  law.plan_constant_speed(circle.length_m(), 0.1);
  control::CartesianTrajectory traj(kin, circle, law);
  if (traj.check(control::JointVector::Zero(3)).status != control::KinematicsStatus::kOk) {
    state.SkipWithError("circle refused");
    return;
  }
  control::JointReference ref;
  control::JointVector tau(3);
  double t = 0.0;
  for (auto _ : state) {
    traj.sample(t, ref);
    model.inverse_dynamics(ref.position, ref.velocity, ref.acceleration, tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
    t = t > 6.0 ? 0.0 : t + 1e-3;
  }
}
BENCHMARK(BM_Delta3CycleGeneric);

/// The peer: the same cycle written the textbook way, after checking it gives our torques.
void BM_Delta3CyclePlain(benchmark::State& state) {
  const Delta3Cycle cycle;
  const PlainDelta3 plain(control::Delta3Geometry{}, control::Delta3Inertia{});
  const CirclePool pool;
  PlainDelta3Cycle out;
  for (int k = 0; k < kPool; ++k) {
    Vec3 ours;
    if (!cycle.run(pool.p[k], pool.pd[k], pool.pdd[k], ours) || !plain.cycle(pool.p[k], pool.pd[k], pool.pdd[k], out) ||
        (ours - Vec3(out.tau)).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + ours.cwiseAbs().maxCoeff())) {
      state.SkipWithError("the plain reference disagrees");
      return;
    }
  }
  int k = 0;
  for (auto _ : state) {
    if (!plain.cycle(pool.p[k], pool.pd[k], pool.pdd[k], out)) state.SkipWithError("plain cycle failed");
    benchmark::DoNotOptimize(out.tau.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPool;
  }
}
BENCHMARK(BM_Delta3CyclePlain);

/// Joint positions of the hexa along a 1 kHz path (a circle with a turning wobble), closed so
/// that the pool wraps without a jump: each FK starts from the previous cycle's pose.
struct HexaPool {
  explicit HexaPool(control::HexaKinematics& kin) {
    for (int k = 0; k < kPool; ++k) {
      const double t = 2.0 * kPi * k / kPool;
      control::TaskPose pose = kin.home();
      pose.position_m += Vec3(0.04 * std::sin(t), 0.04 * std::cos(t), 0.02 * std::sin(2 * t));
      pose.rotation = (Eigen::AngleAxisd(0.1 * std::sin(t), Vec3::UnitZ()) * Eigen::AngleAxisd(0.05 * std::cos(t), Vec3::UnitX()))
                          .toRotationMatrix();
      control::JointVector q;
      kin.inverse(pose, control::JointVector::Zero(6), q);
      joints.push_back(q);
      poses.push_back(pose);
    }
  }
  std::vector<control::JointVector> joints;
  std::vector<control::TaskPose> poses;
};

void BM_HexaFk(benchmark::State& state) {
  control::HexaKinematics kin{control::HexaGeometry{}};
  const HexaPool pool(kin);
  kin.set_warm_start(pool.poses[kPool - 1]);
  control::TaskPose pose;
  int k = 0;
  for (auto _ : state) {
    if (kin.forward(pool.joints[k], pose) != control::KinematicsStatus::kOk) state.SkipWithError("hexa fk failed");
    benchmark::DoNotOptimize(pose.position_m.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPool;
  }
  state.counters["iterations"] = kin.last_iterations();
}
BENCHMARK(BM_HexaFk);

/// From the home pose every time: the warm start no cycle-to-cycle use enjoys.
void BM_HexaFkFromHome(benchmark::State& state) {
  control::HexaKinematics kin{control::HexaGeometry{}};
  const HexaPool pool(kin);
  control::TaskPose pose;
  int k = 0;
  for (auto _ : state) {
    kin.set_warm_start(kin.home());
    if (kin.forward(pool.joints[k], pose) != control::KinematicsStatus::kOk) state.SkipWithError("hexa fk failed");
    benchmark::DoNotOptimize(pose.position_m.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPool;
  }
}
BENCHMARK(BM_HexaFkFromHome);

/// The peer: MINPACK's hybrd on the same constraints, from the same warm start (the previous
/// cycle's solution), after checking that both land on the path's poses.
void BM_HexaFkMinpack(benchmark::State& state) {
  control::HexaKinematics kin{control::HexaGeometry{}};
  const HexaPool pool(kin);
  control::TaskPose ours, peer = pool.poses[kPool - 1];
  kin.set_warm_start(pool.poses[kPool - 1]);
  for (int k = 0; k < kPool; ++k) {
    if (kin.forward(pool.joints[k], ours) != control::KinematicsStatus::kOk || !minpack_hexa_fk(kin, pool.joints[k], peer) ||
        (ours.position_m - peer.position_m).norm() > 1e-9 || (ours.rotation - peer.rotation).cwiseAbs().maxCoeff() > 1e-9) {
      state.SkipWithError("MINPACK and HexaKinematics::forward disagree");
      return;
    }
  }
  int k = 0;
  for (auto _ : state) {
    if (!minpack_hexa_fk(kin, pool.joints[k], peer)) state.SkipWithError("MINPACK fk failed");
    benchmark::DoNotOptimize(peer.position_m.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kPool;
  }
}
BENCHMARK(BM_HexaFkMinpack);

}  // namespace
}  // namespace motion::bench
