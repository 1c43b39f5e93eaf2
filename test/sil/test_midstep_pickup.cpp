// Issue 12: the payload picked up or put down within a step (not at a step's start), on the ODE
// plant: the nearest library controller is back in the loop within 4 steps of the change, with
// exact sensors and with the realistic robot (the firmware estimating its state). The full
// table, more phases and seeds: tools/pickup-sweep (docs/estimation.md, "Mid-step pickup").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gait_library.h"
#include "walk/walk_session.h"

namespace biped::walk {
namespace {

constexpr int kChangeStep = 6;
constexpr int kGoalSteps = 4;

int nearestController(double kg) {
  int best = 0;
  for (int r = 1; r < gains::kGaitCount; ++r)
    if (std::abs(gains::kGaits[r].nominal_payload_kg - kg) <
        std::abs(gains::kGaits[best].nominal_payload_kg - kg) - 1e-9)
      best = r;
  return best;
}

// Walks through a change from `from_kg` to `to_kg` at phase s of step kChangeStep; returns N, the
// first count of steps after the change step from which the nearest controller stays in the loop.
int stepsToNearest(double from_kg, double to_kg, double phase, bool realistic, std::uint64_t seed) {
  WalkOptions o;
  o.plant = "ode";
  o.steps = kChangeStep + kGoalSteps + 3;
  o.supervisor.mode = SupervisorMode::kBracket;
  char spec[96];
  std::snprintf(spec, sizeof spec, "0:%g,%d+%.4f:%g", from_kg, kChangeStep, phase * gains::kGaits[0].step_duration_s,
                to_kg);
  std::string error;
  EXPECT_TRUE(plant::PayloadSchedule::parse(spec, o.payload, error)) << error;
  if (realistic) {
    sim::RobotProfileOptions robot;
    robot.profile = "realistic";
    robot.groups = sim::kAllGroups;
    o.robot = sim::drawRobotProfile(robot, seed);
    o.estimation.mode = EstimationMode::kEstimated;
  }
  const WalkResult r = runWalk(gains::kGaits, gains::kGaitCount, o);
  EXPECT_FALSE(r.fell) << spec << ": " << r.fall_reason;
  const int n = static_cast<int>(r.steps.size());
  const int target = nearestController(to_kg);
  int k = n;
  while (k > kChangeStep + 1 && r.steps[k - 1].controller_index == target) --k;
  std::printf("%s %s seed %llu: nearest from %d steps after the change\n", spec, realistic ? "realistic" : "ideal",
              static_cast<unsigned long long>(seed), k - kChangeStep);
  return k - kChangeStep;
}

TEST(MidStepPickup, IdealNearestWithinFourSteps) {
  EXPECT_LE(stepsToNearest(0.0, 0.25, 0.5, false, 1), kGoalSteps);
  EXPECT_LE(stepsToNearest(0.25, 0.0, 0.8, false, 1), kGoalSteps);
}

TEST(MidStepPickup, RealisticNearestWithinFourSteps) {
  EXPECT_LE(stepsToNearest(0.0, 0.25, 0.5, true, 1), kGoalSteps);
  EXPECT_LE(stepsToNearest(0.25, 0.0, 0.8, true, 1), kGoalSteps);
}

}  // namespace
}  // namespace biped::walk
