// The ODE plant against the reference plant (the exact hybrid model): the same controller, the
// same payload, the same start; the steady step's energy, length and duration agree within bounds
// above what docs/results-ode.md measures over 100 steps at ODE's 0.25 ms (about -0.22 %, -0.04 %,
// +0.21 %; at 0.1 ms -0.09 %, -0.02 %, +0.08 %: the gap is ODE's first-order integration, linear in
// the step), so a change to either plant that moves them apart fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "walking/walking_controller.h"
#include "gait_library.h"
#include "ode/ode_plant.h"
#include "reference/reference_plant.h"

namespace biped::sim {
namespace {

struct Steady {
  double energy_J = 0.0, length_m = 0.0, duration_s = 0.0;
};

// Walks `steps` steps with the fixed controller `r` at its own mass from its fixed point; the
// mean of the last `window` steps.
Steady walkSteady(Plant& plant, int r, int steps, int window) {
  SupervisorConfig cfg;
  cfg.mode = SupervisorMode::kOff;
  cfg.fixed_controller = r;
  WalkingController ctrl(gains::kGaits, gains::kGaitCount, cfg, r);
  const GaitParameters& g = gains::kGaits[r];
  plant.reset(Eigen::Map<const Vec7<double>>(g.fixed_point), Eigen::Map<const Vec7<double>>(g.fixed_point + kNumCoords),
              kLeftLeg);
  const double time_limit = 2.0 * steps * g.step_duration_s + 1.0;
  while (plant.stepsCompleted() < steps && !plant.failure().failed && plant.time() < time_limit)
    plant.advanceHeld(ctrl.tick(plant.sense()).command, 1e-3);
  EXPECT_FALSE(plant.failure().failed) << plant.name() << ": " << plant.failure().reason;
  EXPECT_EQ(plant.stepsCompleted(), steps) << plant.name();
  Steady s;
  if (plant.stepsCompleted() < steps) return s;
  for (int k = steps - window; k < steps; ++k) {
    const StepRecord& step = plant.steps()[static_cast<std::size_t>(k)];
    s.energy_J += step.energy_J / window;
    s.length_m += step.length_m / window;
    s.duration_s += step.duration_s / window;
  }
  return s;
}

TEST(OdeAgreement, SteadyStepMatchesTheReferencePlant) {
  const int r = 5;  // the 250 g controller, the SIL scenario's
  const double payload = gains::kGaits[r].nominal_payload_kg;
  const int steps = 20, window = 10;
  plant::ReferencePlant reference(plant::ReferencePlantOptions{}, plant::PayloadSchedule(payload));
  OdePlant ode(OdePlantOptions{}, [payload](int, double) { return payload; });
  const Steady a = walkSteady(reference, r, steps, window);
  const Steady b = walkSteady(ode, r, steps, window);
  ASSERT_FALSE(HasFailure());
  auto rel = [](double ode_value, double ref_value) { return (ode_value - ref_value) / ref_value; };
  const double de = rel(b.energy_J, a.energy_J), dl = rel(b.length_m, a.length_m), dt = rel(b.duration_s, a.duration_s);
  std::printf("steps %d-%d at %.0f g, ODE vs reference: energy %.4f vs %.4f J (%+.3f%%), length %.5f vs %.5f m "
              "(%+.3f%%), duration %.5f vs %.5f s (%+.3f%%)\n",
              steps - window + 1, steps, payload * 1000, b.energy_J, a.energy_J, 100 * de, b.length_m, a.length_m,
              100 * dl, b.duration_s, a.duration_s, 100 * dt);
  EXPECT_LT(std::abs(de), 3e-3);
  EXPECT_LT(std::abs(dl), 1e-3);
  EXPECT_LT(std::abs(dt), 3e-3);
}

}  // namespace
}  // namespace biped::sim
