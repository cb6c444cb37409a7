// One control cycle for six axes: trajectory sample + computed torque (RNEA) + friction
// feedforward + torque limits, as the RT loop runs it.
#include <benchmark/benchmark.h>

#include "control/laws/computed_torque.hpp"
#include "control/models/chain_dynamics.hpp"
#include "control/trajectory/synchronized_move.hpp"
#include "tools/bench/bench_model.hpp"

namespace motion::bench {
namespace {

void BM_ControlCycle(benchmark::State& state) {
  control::ChainDynamics model(six_axis_model());
  const Eigen::Index n = model.dof();
  control::CtcConfig config;
  config.torque_limit_nm = control::JointVector::Constant(n, 150.0);
  for (auto& a : config.axis) a = {25.0, 1.0};
  config.friction.enabled = true;
  for (auto& f : config.friction.friction.joint) f = {2.0, 2.5, 0.05, 0.3, 0.01};
  control::ComputedTorqueController ctc(model, config);

  control::JointLimits limits;
  limits.velocity = control::JointVector::Constant(n, 2.0);
  limits.acceleration = control::JointVector::Constant(n, 8.0);
  limits.jerk = control::JointVector::Constant(n, 80.0);
  control::SCurveTrajectory traj;
  const StatePool pool(n);
  if (traj.plan(pool.q[0], pool.q[1], limits) != control::PlanStatus::kOk) {
    state.SkipWithError("plan failed");
    return;
  }
  control::JointReference ref;
  ref.resize(n);
  control::JointState js;
  js.resize(n);
  control::JointVector tau(n);
  const double dt = 1e-3;
  double t = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    traj.sample(t, ref);
    js.position = pool.q[k];
    js.velocity = pool.qd[k];
    benchmark::DoNotOptimize(ctc.update(ref, js, dt, tau));
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
    t = t + dt > traj.duration() ? 0.0 : t + dt;
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_ControlCycle);

}  // namespace
}  // namespace motion::bench
