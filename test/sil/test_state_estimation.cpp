// The firmware's state estimate scored against the plant's truth on realistic ODE walks
// (--robot realistic: 17-bit encoders, no joint velocities, noisy biased gyro, the IMU's noisy
// offset pitch, bouncing switches, one tick of latency, friction and body errors), three seeds.
// The estimate is compared with the truth at the instant the sample was taken (one tick before
// it reached the firmware). Velocity errors within 15 ms of a touchdown are left out: the impact
// is a jump the filter spreads over a few ms by design.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/allocation_counter.h"
#include "support/realistic_walk_rig.h"

namespace biped::sim {
namespace {

struct Scores {
  double velocity_rms = 0, pitch_rms = 0, pitch_rate_rms = 0, bias_error = 0, offset_error = 0;
  int steps = 0;
  bool fell = false;
  std::uint64_t tick_allocations = 0;  // heap allocations inside the firmware's ticks
};

Scores walkAndScore(std::uint64_t seed) {
  RealisticWalkOptions o;
  o.robot_seed = seed;
  RealisticWalkRig rig(o);
  double v_sq = 0, p_sq = 0, r_sq = 0;
  long v_n = 0, p_n = 0;
  double last_touchdown_s = 0;
  Scores sc;
  while (rig.walking(8)) {
    const SensedState s = rig.sample();
    const SensorTruth& truth = rig.truthOfSample();
    WalkingController::Tick t;
    {
      const test::AllocationScope scope;
      t = rig.controller().tick(s);
      sc.tick_allocations += scope.allocations();
    }
    const double now = rig.plant().time();
    if (t.touchdown) last_touchdown_s = now;
    if (now > 0.2) {  // after the filters' start
      const double e = t.estimated.torso_pitch - truth.torso_pitch;
      const double er = t.estimated.torso_pitch_rate - truth.torso_pitch_rate;
      p_sq += e * e;
      r_sq += er * er;
      ++p_n;
      if (now - last_touchdown_s > 0.015) {
        for (int j = 0; j < kNumPhysicalJoints; ++j) {
          const double ev = t.estimated.joint_velocity[j] - truth.joint_velocity[j];
          v_sq += ev * ev;
        }
        v_n += kNumPhysicalJoints;
      }
    }
    rig.advance(t.command);
  }
  sc.steps = rig.plant().stepsCompleted();
  sc.fell = rig.plant().failure().failed;
  sc.velocity_rms = std::sqrt(v_sq / static_cast<double>(v_n));
  sc.pitch_rms = std::sqrt(p_sq / static_cast<double>(p_n));
  sc.pitch_rate_rms = std::sqrt(r_sq / static_cast<double>(p_n));
  const TorsoPitchFilter& f = rig.controller().estimator().pitchFilter();
  sc.bias_error = std::abs(f.gyroBias() - rig.sensors().gyroBias());
  sc.offset_error = std::abs(f.mountingOffset() - rig.sensors().imuOffset());
  return sc;
}

// Measured (536c293, seeds 1-3): velocity 2.0-3.1e-2 rad/s, pitch 0.4-1.2e-3 rad (the toe line at
// the contact), rate 5.3-5.4e-3 rad/s (the gyro's white noise), bias 0.6-1.8e-4 rad/s, offset
// 0.3-1.2e-3 rad (docs/estimation.md has the campaign's figures).
TEST(StateEstimation, TracksTheTruthOnRealisticWalks) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Scores s = walkAndScore(seed);
    std::printf(
        "seed %llu: %d steps%s; joint velocity RMS %.2e rad/s, pitch RMS %.2e rad, pitch rate RMS %.2e rad/s, "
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
