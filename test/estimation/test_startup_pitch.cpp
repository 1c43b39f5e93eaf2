// The first step on the realistic robot (ODE plant, --robot realistic, estimated state), started
// on a non-zero-payload controller at its own payload as the energy campaign's oracle does: the
// pitch estimate against the plant's truth over step 1, and no fall in the first two steps.
// Before the start-up toe-line fix (docs/estimation.md, "Start-up") step 1 walked on the IMU's
// pitch, its mounting offset and first noise sample included: +16.5 and +18.0 mrad over step 1 on
// robot seeds 4 and 6, which fell in step 2 with controllers 2 and 6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "support/realistic_walk_rig.h"

namespace biped::sim {
namespace {

struct FirstSteps {
  double max_pitch_error = 0;  // rad, over step 1 (the firmware's step 0)
  int steps = 0;
  bool fell = false;
};

FirstSteps walkTwoSteps(std::uint64_t seed, int controller) {
  RealisticWalkOptions o;
  o.robot_seed = seed;
  o.controller = controller;
  o.payload_kg = gains::kGaits[controller].nominal_payload_kg;
  o.supervisor.mode = SupervisorMode::kOff;
  o.supervisor.fixed_controller = controller;
  RealisticWalkRig rig(o);
  FirstSteps r;
  while (rig.walking(2)) {
    const SensedState s = rig.sample();
    const WalkingController::Tick t = rig.controller().tick(s);
    if (t.step == 0)
      r.max_pitch_error =
          std::max(r.max_pitch_error, std::abs(t.estimated.torso_pitch - rig.truthOfSample().torso_pitch));
    rig.advance(t.command);
  }
  r.steps = rig.plant().stepsCompleted();
  r.fell = rig.plant().failure().failed;
  return r;
}

// Measured after the fix: 0.66-1.76 mrad on seeds 1-8 (before: 1.0-26.4 mrad, the IMU's error).
TEST(StartupPitch, StepOneWalksOnTheToeLineNotTheImuOffset) {
  for (int controller : {2, 6}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const FirstSteps r = walkTwoSteps(seed, controller);
      std::printf("controller %d, robot seed %llu: step 1 pitch error max %.2e rad, %d steps%s\n", controller,
                  static_cast<unsigned long long>(seed), r.max_pitch_error, r.steps, r.fell ? " FELL" : "");
      EXPECT_FALSE(r.fell) << "controller " << controller << ", seed " << seed;
      EXPECT_LT(r.max_pitch_error, 4e-3) << "controller " << controller << ", seed " << seed;
    }
  }
}

}  // namespace
}  // namespace biped::sim
