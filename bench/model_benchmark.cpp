// Time per call of the model's main quantities (Google Benchmark). Run: tools/bench
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "model/model.h"

namespace biped {
namespace {

struct Fixture {
  Vec7<double> q, qd;
  Vec6<double> u;
  Fixture() {
    q << -0.35, 0.2, 0.3, 0.25, 0.4, -0.8, 0.05;
    qd << 0.8, -0.3, -1.2, 0.9, 0.2, -0.1, -0.4;
    u << 5, -3, 2, 1, -0.5, 0.3;
  }
};

void BM_MassMatrix(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    const LinkTrig<double> t(f.q, f.qd);
    const MassDistribution& d = pinnedMassDistribution();
    benchmark::DoNotOptimize(distributionMassMatrix<double>(d.K, d.link_inertia, t));
    f.q[0] += 1e-9;
  }
}
BENCHMARK(BM_MassMatrix);

void BM_Bias(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    const LinkTrig<double> t(f.q, f.qd);
    const MassDistribution& d = pinnedMassDistribution();
    benchmark::DoNotOptimize(distributionVelocityProduct<double>(d.K, t) +
                             distributionGravity<double>(d.first_moment, t));
    f.q[0] += 1e-9;
  }
}
BENCHMARK(BM_Bias);

void BM_AllDynamicsTerms(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(computeDynamicsTerms<double>(f.q, f.qd));
    f.q[0] += 1e-9;
  }
}
BENCHMARK(BM_AllDynamicsTerms);

void BM_ForwardDynamicsWithReaction(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solveStance<double>(f.q, f.qd, f.u, 0.25));
    f.q[0] += 1e-9;
  }
}
BENCHMARK(BM_ForwardDynamicsWithReaction);

void BM_ImpactMap(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(impactMap<double>(f.q, f.qd, 0.25));
    f.q[0] += 1e-9;
  }
}
BENCHMARK(BM_ImpactMap);

// Bank of K candidates: terms, factorization and all K accelerations, per call.
void BM_PayloadBank(benchmark::State& state) {
  Fixture f;
  const int k = static_cast<int>(state.range(0));
  std::vector<double> payloads(k);
  for (int i = 0; i < k; ++i) payloads[i] = 0.4 * i / std::max(1, k - 1);
  std::vector<Vec7<double>> out(k);
  PayloadBankSolver bank;
  for (auto _ : state) {
    bank.prepare(computeDynamicsTerms<double>(f.q, f.qd), f.u);
    bank.accelerations(payloads.data(), k, out.begin());
    benchmark::DoNotOptimize(out.data());
    f.q[0] += 1e-9;
  }
  state.counters["per_candidate_ns"] = benchmark::Counter(
      static_cast<double>(k), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PayloadBank)->Arg(3)->Arg(9)->Arg(401);

// The same K accelerations by K separate factorizations, for comparison.
void BM_DirectSolves(benchmark::State& state) {
  Fixture f;
  const int k = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const DynamicsTerms<double> d = computeDynamicsTerms<double>(f.q, f.qd);
    for (int i = 0; i < k; ++i) {
      const double p = 0.4 * i / std::max(1, k - 1);
      benchmark::DoNotOptimize(d.M(p).llt().solve(inputForce<double>(f.u) - d.h(p)).eval());
    }
    f.q[0] += 1e-9;
  }
}
BENCHMARK(BM_DirectSolves)->Arg(3)->Arg(9)->Arg(401);

}  // namespace
}  // namespace biped

BENCHMARK_MAIN();
