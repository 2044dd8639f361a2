// Boom dynamics benchmarks: boomrt's RNE (joint forces and both wrenches), mass
// matrix and forward dynamics, and KDL's RNE on the same chain and the same states,
// so one run gives the ratio. This file holds the benchmark binary's main().
#include <benchmark/benchmark.h>

#include "boom_bench_states.hpp"

#if BOOMRT_HAVE_KDL
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "kdl_reference.hpp"
#endif

namespace boomrt::bench {
namespace {

void BM_boomrt_rnea(benchmark::State& state) {
  const BoomBench& b = boom_bench();
  Data<double, 5> data;
  std::size_t k = 0;
  for (auto _ : state) {
    const BoomState& s = b.states[k++ % kStates];
    benchmark::DoNotOptimize(rnea(b.model, data, s.q, s.qd, s.qdd));
    Wrench<double> mount = mount_wrench(data);
    Wrench<double> cg = cg_wrench(b.model, mount);
    benchmark::DoNotOptimize(mount);
    benchmark::DoNotOptimize(cg);
  }
}
BENCHMARK(BM_boomrt_rnea);

void BM_boomrt_mass_matrix(benchmark::State& state) {
  const BoomBench& b = boom_bench();
  Data<double, 5> data;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mass_matrix(b.model, data, b.states[k++ % kStates].q));
  }
}
BENCHMARK(BM_boomrt_mass_matrix);

void BM_boomrt_forward_dynamics(benchmark::State& state) {
  const BoomBench& b = boom_bench();
  Data<double, 5> data;
  std::size_t k = 0;
  for (auto _ : state) {
    const BoomState& s = b.states[k++ % kStates];
    benchmark::DoNotOptimize(forward_dynamics(b.model, data, s.q, s.qd, s.tau));
    benchmark::DoNotOptimize(data.qdd);
  }
}
BENCHMARK(BM_boomrt_forward_dynamics);

#if BOOMRT_HAVE_KDL
void BM_kdl_rnea(benchmark::State& state) {
  const BoomBench& b = boom_bench();
  KDL::Chain chain = test::kdl_chain(b.params);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -b.params.gravity_mps2));
  KDL::Wrenches ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::vector<KDL::JntArray> q(kStates, KDL::JntArray(5)), qd = q, qdd = q;
  for (std::size_t i = 0; i < kStates; ++i) {
    q[i].data = b.states[i].q;
    qd[i].data = b.states[i].qd;
    qdd[i].data = b.states[i].qdd;
  }
  KDL::JntArray tau(5);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % kStates;
    benchmark::DoNotOptimize(solver.CartToJnt(q[i], qd[i], qdd[i], ext, tau));
    benchmark::DoNotOptimize(tau.data);
  }
}
BENCHMARK(BM_kdl_rnea);
#endif

}  // namespace
}  // namespace boomrt::bench

BENCHMARK_MAIN();
