// Touchdowns without torque spikes on the realistic robot (issue 20): the firmware sees the
// impact in its encoders, swaps the legs at once and restarts its velocity filter on the model's
// impact map, so each touchdown's peak |u| (the step's first 30 ms) stays within 1.5 times the
// ideal robot's at the same touchdown. Before, the filtered velocities lagged the impact's jump
// while the control law already acted on the new stance leg: 29 of 29 touchdowns above 60 N m
// and 24 at the 150 N m limit (seed 2, 250 g), which `--touchdown-velocity filter` still shows.
// And the ramp-in: the supervisor is given the torque the motors apply while it ramps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "gait_library.h"
#include "support/realistic_walk_rig.h"
#include "walk/walk_session.h"

namespace biped {
namespace {

walk::WalkResult walkOde(double payload_kg, std::uint64_t robot_seed, bool realistic, bool impact_map,
                         int firmware_latency_ticks = 1) {
  walk::WalkOptions o;
  o.plant = "ode";
  o.payload = plant::PayloadSchedule(payload_kg);
  o.steps = 16;
  o.supervisor.mode = SupervisorMode::kBracket;
  if (realistic) {
    sim::RobotProfileOptions robot;
    robot.profile = "realistic";
    robot.groups = sim::kAllGroups;
    robot.seed = robot_seed;
    o.robot = sim::drawRobotProfile(robot);
  }
  o.estimation.impact_map_velocities = impact_map;
  o.estimation.sensor_latency_ticks = firmware_latency_ticks;
  return walk::runWalk(gains::kGaits, gains::kGaitCount, o);
}

// Seeds and masses chosen before looking (not among the seeds of any document).
TEST(TouchdownTorque, EveryTouchdownWithinOneAndAHalfTimesTheIdealRobots) {
  for (const auto& [seed, payload] : {std::pair<std::uint64_t, double>{31, 0.13}, {32, 0.31}}) {
    const walk::WalkResult ideal = walkOde(payload, 0, false, true);
    const walk::WalkResult fixed = walkOde(payload, seed, true, true);
    const walk::WalkResult before = walkOde(payload, seed, true, false);
    ASSERT_FALSE(ideal.fell || fixed.fell || before.fell) << seed;
    double worst = 0.0, worst_before = 0.0;
    const std::size_t n = std::min({ideal.steps.size(), fixed.steps.size(), before.steps.size()});
    for (std::size_t k = 1; k < n; ++k) {
      const double reference = ideal.steps[k].touchdown_peak_torque_Nm;
      worst = std::max(worst, fixed.steps[k].touchdown_peak_torque_Nm / reference);
      worst_before = std::max(worst_before, before.steps[k].touchdown_peak_torque_Nm / reference);
      EXPECT_LE(fixed.steps[k].touchdown_peak_torque_Nm, 1.5 * reference) << "seed " << seed << " touchdown " << k;
    }
    std::printf("robot seed %llu at %.0f g: worst touchdown peak / ideal %.2f (filter alone: %.2f)\n",
                static_cast<unsigned long long>(seed), payload * 1e3, worst, worst_before);
    EXPECT_GT(worst_before, 1.5) << "the behaviour before the fix should still show the spike";
  }
}

// The firmware's latency setting is its own constant, not the plant's (a real firmware is not
// told its robot's): one tick off either way on a robot with one tick (realistic seed 33 at
// 220 g) still walks, with every controller within one library slot of the nearest. Measured:
// p_hat is about 20 g higher per tick the setting is too short (0 ticks: 248 g, 1: 229 g,
// 2: 210 g over steps 6-12), the supervisor pairing each state with the wrong torque.
TEST(TouchdownTorque, WalksWithAFirmwareLatencySettingThatIsNotThePlants) {
  for (int latency : {0, 2}) {
    const walk::WalkResult r = walkOde(0.22, 33, true, true, latency);
    ASSERT_FALSE(r.fell) << "firmware latency " << latency;
    for (const walk::StepReport& s : r.steps) {
      if (s.k < 5) continue;
      EXPECT_NEAR(s.controller_payload_kg, 0.2, 0.05 + 1e-9) << "latency " << latency << " step " << s.k;
    }
  }
}

// Ramp-in (50 ms): the command and the torque the supervisor's estimators predict with are
// scaled alike. Before, the supervisor was given the unscaled torque; measured on realistic seed 4
// at 250 g: the 250 g controller from step 3 with the ramp, from step 2 without it.
TEST(TouchdownTorque, RampInGivesTheSupervisorTheRampedTorque) {
  sim::RealisticWalkOptions o;
  o.robot_seed = 4;
  o.payload_kg = 0.25;
  sim::RealisticWalkRig rig(o);
  const int wanted = rig.controller().supervisor().nearestController(0.25);
  double start = -1.0;
  int controller_in_step_2 = -1;
  while (rig.walking(3)) {
    const SensedState s = rig.sample();
    if (start < 0.0) start = s.time_s;
    const double scale = std::clamp((s.time_s - start) / 0.05, 0.0, 1.0);
    const WalkingController::Tick t = rig.controller().tick(s, scale);
    if (t.step == 1) controller_in_step_2 = t.active_index;
    rig.advance(t.command);
  }
  ASSERT_FALSE(rig.plant().failure().failed);
  EXPECT_EQ(controller_in_step_2, wanted);
}

}  // namespace
}  // namespace biped
