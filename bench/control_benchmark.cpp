// Time per tick of the control law and of the supervisor (Google Benchmark). Run: tools/bench
#include <benchmark/benchmark.h>

#include "control/hzd_control_law.h"
#include "gait_library.h"
#include "supervisor/supervisor.h"

namespace biped {
namespace {

Vec7<double> q0() { return Eigen::Map<const Vec7<double>>(gains::kGaits[4].fixed_point); }
Vec7<double> qd0() { return Eigen::Map<const Vec7<double>>(gains::kGaits[4].fixed_point + 7); }

void BM_ControlLaw(benchmark::State& state) {
  Vec7<double> q = q0(), qd = qd0();
  for (auto _ : state) {
    benchmark::DoNotOptimize(hzdControl(gains::kGaits[4], q, qd));
    q[kTorsoPitch] += 1e-9;
  }
}
BENCHMARK(BM_ControlLaw);

// One supervisor tick: the model terms (shared with the control law in the firmware) are
// computed outside, as in WalkingController::tick.
void BM_SupervisorTick(benchmark::State& state) {
  SupervisorConfig cfg;
  cfg.mode = static_cast<SupervisorMode>(state.range(0));
  cfg.window_fraction = 100.0;  // keep the window open: every tick integrates every estimator
  Supervisor sup(gains::kGaits, gains::kGaitCount, cfg);
  sup.onStepStart();
  Vec7<double> q = q0(), qd = qd0();
  const DynamicsTerms<double> terms = computeDynamicsTerms<double>(q, qd);
  const Vec6<double> u = Vec6<double>::Constant(2.0);
  for (auto _ : state) {
    qd[0] += 1e-9;
    sup.update(terms, qd, u, 1e-3);
  }
  state.SetLabel(supervisorModeName(cfg.mode));
  state.counters["estimators"] = sup.bank().count();
}
BENCHMARK(BM_SupervisorTick)
    ->Arg(static_cast<int>(SupervisorMode::kBracket))
    ->Arg(static_cast<int>(SupervisorMode::kBank9))
    ->Arg(static_cast<int>(SupervisorMode::kBank401));

}  // namespace
}  // namespace biped
