// The firmware's state estimate scored against the plant's truth on realistic ODE walks
// (--robot realistic: 17-bit encoders, no joint velocities, noisy biased gyro, the IMU's noisy
// offset pitch, bouncing switches, one tick of latency, friction and body errors), three seeds.
// The estimate is compared with the truth at the instant the sample was taken (one tick before
// it reached the firmware). Velocity errors within 15 ms of a touchdown are left out: the impact
// is a jump the filter spreads over a few ms by design.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>

#include "support/allocation_counter.h"
#include "gait_library.h"
#include "ode/ode_plant.h"
#include "ode/sensor_truth_source.h"
#include "robot_profile.h"
#include "sensors/robot_sensors.h"
#include "walking/walking_controller.h"

namespace biped::sim {
namespace {

struct Scores {
  double velocity_rms = 0, pitch_rms = 0, pitch_rate_rms = 0, bias_error = 0, offset_error = 0;
  int steps = 0;
  bool fell = false;
  std::uint64_t tick_allocations = 0;  // heap allocations inside the firmware's ticks
};

Scores walkAndScore(std::uint64_t seed) {
  RobotProfileOptions options;
  options.profile = "realistic";
  options.groups = kAllGroups;
  const RobotProfile robot = drawRobotProfile(options, seed);
  OdePlantOptions plant_options;
  plant_options.truth_errors = robot.truth;
  OdePlant plant(plant_options, [](int, double) { return 0.25; });
  const GaitParameters& gait = gains::kGaits[0];
  plant.reset(Eigen::Map<const Vec7<double>>(gait.fixed_point), Eigen::Map<const Vec7<double>>(gait.fixed_point + 7), kLeftLeg);
  RobotSensors sensors(robot.sensors, 1000.0, robot.sensor_seed);
  SupervisorConfig supervisor;
  EstimationSettings estimation;
  estimation.mode = EstimationMode::kEstimated;
  WalkingController controller(gains::kGaits, gains::kGaitCount, supervisor, 0, kLeftLeg, TouchdownSettings{}, estimation);
  std::deque<SensorTruth> truths;  // the truth of each sample until it is published
  double v_sq = 0, p_sq = 0, r_sq = 0;
  long v_n = 0, p_n = 0;
  double last_touchdown_s = 0;
  Scores sc;
  while (plant.stepsCompleted() < 8 && !plant.failure().failed) {
    truths.push_back(sensorTruth(plant));
    SensedState s = sensors.sample(truths.back());
    s.time_s = static_cast<double>(std::llround(plant.time() * 1e6) + 1) * 1e-6;
    const SensorTruth& truth = truths.size() > static_cast<std::size_t>(robot.sensors.latency_ticks) ? truths.front() : truths.back();
    WalkingController::Tick t;
    {
      const test::AllocationScope scope;
      t = controller.tick(s);
      sc.tick_allocations += scope.allocations();
    }
    if (t.touchdown) last_touchdown_s = plant.time();
    if (plant.time() > 0.2) {  // after the filters' start
      const double e = t.estimated.torso_pitch - truth.torso_pitch;
      const double er = t.estimated.torso_pitch_rate - truth.torso_pitch_rate;
      p_sq += e * e;
      r_sq += er * er;
      ++p_n;
      if (plant.time() - last_touchdown_s > 0.015) {
        for (int j = 0; j < kNumPhysicalJoints; ++j) {
          const double ev = t.estimated.joint_velocity[j] - truth.joint_velocity[j];
          v_sq += ev * ev;
        }
        v_n += kNumPhysicalJoints;
      }
    }
    if (truths.size() > static_cast<std::size_t>(robot.sensors.latency_ticks)) truths.pop_front();
    plant.advanceHeld(t.command, 1e-3);
  }
  sc.steps = plant.stepsCompleted();
  sc.fell = plant.failure().failed;
  sc.velocity_rms = std::sqrt(v_sq / static_cast<double>(v_n));
  sc.pitch_rms = std::sqrt(p_sq / static_cast<double>(p_n));
  sc.pitch_rate_rms = std::sqrt(r_sq / static_cast<double>(p_n));
  const TorsoPitchFilter& f = controller.estimator().pitchFilter();
  sc.bias_error = std::abs(f.gyroBias() - sensors.gyroBias());
  sc.offset_error = std::abs(f.mountingOffset() - sensors.imuOffset());
  return sc;
}

// Measured (docs/estimation.md): velocity 1.9-3.0e-2 rad/s, pitch 0.5-1.3e-3 rad (the toe line at
// the contact), rate 5.4e-3 rad/s (the gyro's white noise), bias 2e-5-1.2e-4 rad/s, offset 0.4-1.3e-3 rad.
TEST(StateEstimation, TracksTheTruthOnRealisticWalks) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Scores s = walkAndScore(seed);
    std::printf("seed %llu: %d steps%s; joint velocity RMS %.2e rad/s, pitch RMS %.2e rad, pitch rate RMS %.2e rad/s, "
                "gyro bias error %.2e rad/s, mounting offset error %.2e rad\n",
                static_cast<unsigned long long>(seed), s.steps, s.fell ? " FELL" : "", s.velocity_rms, s.pitch_rms,
                s.pitch_rate_rms, s.bias_error, s.offset_error);
    EXPECT_FALSE(s.fell) << "seed " << seed;
    EXPECT_EQ(s.tick_allocations, 0u) << "seed " << seed << ": the estimating tick allocated";
    EXPECT_EQ(s.steps, 8) << "seed " << seed;
    EXPECT_LT(s.velocity_rms, 0.05) << "seed " << seed;
    EXPECT_LT(s.pitch_rms, 2e-3) << "seed " << seed;
    EXPECT_LT(s.pitch_rate_rms, 0.01) << "seed " << seed;
    EXPECT_LT(s.bias_error, 5e-4) << "seed " << seed;
    EXPECT_LT(s.offset_error, 2e-3) << "seed " << seed;
  }
}

}  // namespace
}  // namespace biped::sim
