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
#include <deque>

#include "gait_library.h"
#include "ode/ode_plant.h"
#include "ode/sensor_truth_source.h"
#include "robot_profile.h"
#include "sensors/robot_sensors.h"
#include "walking/walking_controller.h"

namespace biped::sim {
namespace {

struct FirstSteps {
  double max_pitch_error = 0;  // rad, over step 1 (the firmware's step 0)
  int steps = 0;
  bool fell = false;
};

FirstSteps walkTwoSteps(std::uint64_t seed, int controller) {
  RobotProfileOptions options;
  options.profile = "realistic";
  options.groups = kAllGroups;
  const RobotProfile robot = drawRobotProfile(options, seed);
  OdePlantOptions plant_options;
  plant_options.truth_errors = robot.truth;
  const GaitParameters& gait = gains::kGaits[controller];
  const double payload = gait.nominal_payload_kg;
  OdePlant plant(plant_options, [payload](int, double) { return payload; });
  plant.reset(Eigen::Map<const Vec7<double>>(gait.fixed_point), Eigen::Map<const Vec7<double>>(gait.fixed_point + 7), kLeftLeg);
  RobotSensors sensors(robot.sensors, 1000.0, robot.sensor_seed);
  SupervisorConfig supervisor;
  supervisor.mode = SupervisorMode::kOff;
  supervisor.fixed_controller = controller;
  EstimationSettings estimation;
  estimation.mode = EstimationMode::kEstimated;
  estimation.sensor_latency_ticks = robot.sensors.latency_ticks;
  WalkingController walking(gains::kGaits, gains::kGaitCount, supervisor, controller, kLeftLeg, TouchdownSettings{}, estimation);
  std::deque<SensorTruth> truths;  // the truth of each sample until it is published
  FirstSteps r;
  while (plant.stepsCompleted() < 2 && !plant.failure().failed) {
    truths.push_back(sensorTruth(plant));
    SensedState s = sensors.sample(truths.back());
    s.time_s = static_cast<double>(std::llround(plant.time() * 1e6) + 1) * 1e-6;
    const SensorTruth& truth = truths.size() > static_cast<std::size_t>(robot.sensors.latency_ticks) ? truths.front() : truths.back();
    const WalkingController::Tick t = walking.tick(s);
    if (t.step == 0) r.max_pitch_error = std::max(r.max_pitch_error, std::abs(t.estimated.torso_pitch - truth.torso_pitch));
    if (truths.size() > static_cast<std::size_t>(robot.sensors.latency_ticks)) truths.pop_front();
    plant.advanceHeld(t.command, 1e-3);
  }
  r.steps = plant.stepsCompleted();
  r.fell = plant.failure().failed;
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
