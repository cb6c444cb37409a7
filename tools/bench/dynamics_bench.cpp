// RNEA, CRBA and forward dynamics: motiond's chain algorithms (the library the control cycle
// links) against KDL's, each side's model built from the same URDF file.
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "control/io/urdf_loader.hpp"
#include "control/models/coriolis.hpp"
#include "control/models/crba.hpp"
#include "control/models/forward_dynamics.hpp"
#include "control/models/rnea.hpp"
#include "tools/bench/bench_model.hpp"
#include "tools/bench/kdl_chain.hpp"

namespace motion::bench {

const std::string& six_axis_urdf() {
  static const std::string path = std::string(MOTION_ROBOTS_DIR) + "/ur5.urdf";
  return path;
}

const control::ChainModel& six_axis_model() {
  static const control::ChainModel model = control::load_urdf(six_axis_urdf());
  return model;
}

StatePool::StatePool(Eigen::Index n, std::size_t size, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  auto draw = [&] {
    control::JointVector v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng);
    return v;
  };
  for (std::size_t k = 0; k < size; ++k) {
    q.push_back(draw());
    qd.push_back(draw());
    qdd.push_back(draw());
  }
}

namespace {

struct KdlStates {
  explicit KdlStates(const StatePool& pool) {
    for (std::size_t k = 0; k < pool.q.size(); ++k) {
      KDL::JntArray a(6), b(6), c(6);
      for (unsigned i = 0; i < 6; ++i) {
        a(i) = pool.q[k][i];
        b(i) = pool.qd[k][i];
        c(i) = pool.qdd[k][i];
      }
      q.push_back(a);
      qd.push_back(b);
      qdd.push_back(c);
    }
  }
  std::vector<KDL::JntArray> q, qd, qdd;
};

void BM_Rnea(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  control::ChainData data(model);
  const StatePool pool(model.dof());
  control::JointVector tau(model.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    control::rnea(model, data, pool.q[k], pool.qd[k], pool.qdd[k], tau);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_Rnea);

void BM_KdlRnea(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  const KDL::Chain chain = kdl_chain_from_urdf(six_axis_urdf(), model.spec(model.dof() - 1).link_name);
  const control::Vec3& g = model.gravity();
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
  const KdlStates pool(StatePool(model.dof()));
  KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(6);
  std::size_t k = 0;
  for (auto _ : state) {
    solver.CartToJnt(pool.q[k], pool.qd[k], pool.qdd[k], wrenches, tau);
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_KdlRnea);

void BM_Crba(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  control::ChainData data(model);
  const StatePool pool(model.dof());
  control::JointMatrix m(model.dof(), model.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    control::crba(model, data, pool.q[k], m);
    benchmark::DoNotOptimize(m.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_Crba);

void BM_KdlCrba(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  const KDL::Chain chain = kdl_chain_from_urdf(six_axis_urdf(), model.spec(model.dof() - 1).link_name);
  const control::Vec3& g = model.gravity();
  KDL::ChainDynParam dyn(chain, KDL::Vector(g.x(), g.y(), g.z()));
  const KdlStates pool(StatePool(model.dof()));
  KDL::JntSpaceInertiaMatrix m(6);
  std::size_t k = 0;
  for (auto _ : state) {
    dyn.JntToMass(pool.q[k], m);
    benchmark::DoNotOptimize(m.data.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_KdlCrba);

void BM_CoriolisMatrix(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  control::ChainData data(model);
  const StatePool pool(model.dof());
  control::JointMatrix c(model.dof(), model.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    control::coriolis_matrix(model, data, pool.q[k], pool.qd[k], c);
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_CoriolisMatrix);

void BM_ForwardDynamics(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  control::ChainData data(model);
  control::ForwardDynamics fd(model);
  const StatePool pool(model.dof());
  control::JointVector qdd(model.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    fd.compute(model, data, pool.q[k], pool.qd[k], pool.qdd[k], qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_ForwardDynamics);

void BM_KdlForwardDynamics(benchmark::State& state) {
  const control::ChainModel& model = six_axis_model();
  const KDL::Chain chain = kdl_chain_from_urdf(six_axis_urdf(), model.spec(model.dof() - 1).link_name);
  const control::Vec3& g = model.gravity();
  KDL::ChainFdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
  const KdlStates pool(StatePool(model.dof()));
  const KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray qdd(6);
  std::size_t k = 0;
  for (auto _ : state) {
    solver.CartToJnt(pool.q[k], pool.qd[k], pool.qdd[k], wrenches, qdd);
    benchmark::DoNotOptimize(qdd.data.data());
    benchmark::ClobberMemory();
    k = (k + 1) % pool.q.size();
  }
}
BENCHMARK(BM_KdlForwardDynamics);

}  // namespace
}  // namespace motion::bench
