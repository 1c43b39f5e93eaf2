// The firmware's state estimator on synthetic streams: which mode it is in, gaps between states,
// time going back, and the toe-line fixes it takes and refuses.
#include <gtest/gtest.h>

#include "estimation/state_estimator.h"

#include "estimation/toe_line_pitch.h"
#include "gait_library.h"
#include "sensing/joint_map.h"

namespace biped {
namespace {

SensedState rampState(double t, bool with_velocity) {
  SensedState s;
  s.time_s = t;
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    s.joint_position[j] = 0.1 * j + (j + 1) * 0.5 * t;  // joint j turns at 0.5 (j + 1) rad/s
    s.joint_velocity[j] = with_velocity ? (j + 1) * 0.5 : 0.0;
  }
  s.has_joint_velocity = with_velocity;
  s.torso_pitch = 0.02;
  s.torso_pitch_rate = 0.0;
  return s;
}

TEST(StateEstimator, AutoTrustsAnExactStreamAndEstimatesARawOne) {
  StateEstimator exact;
  exact.reset(rampState(0.0, true), kLeftLeg);
  const SensedState a = exact.update(rampState(1e-3, true));
  EXPECT_FALSE(exact.estimatingPitch());
  EXPECT_FALSE(exact.velocitiesFiltered());
  EXPECT_EQ(a.torso_pitch, 0.02);
  EXPECT_EQ(a.joint_velocity[2], 1.5);

  StateEstimator raw;
  raw.reset(rampState(0.0, false), kLeftLeg);
  SensedState b;
  for (int k = 1; k <= 200; ++k) b = raw.update(rampState(k * 1e-3, false));
  EXPECT_TRUE(raw.estimatingPitch());
  EXPECT_TRUE(raw.velocitiesFiltered());
  EXPECT_TRUE(b.has_joint_velocity);
  for (int j = 0; j < kNumPhysicalJoints; ++j) EXPECT_NEAR(b.joint_velocity[j], (j + 1) * 0.5, 1e-6) << j;
  EXPECT_NEAR(b.torso_pitch, 0.02, 1e-3);
}

TEST(StateEstimator, BridgesShortGapsAndRestartsOnLongOnes) {
  StateEstimator e;
  e.reset(rampState(0.0, false), kLeftLeg);
  SensedState s;
  for (int k = 1; k <= 100; ++k) s = e.update(rampState(k * 1e-3, false));
  s = e.update(rampState(0.102, false));  // one state lost
  EXPECT_EQ(e.counters().gaps_bridged, 1);
  EXPECT_NEAR(s.joint_velocity[0], 0.5, 1e-6);  // the ramp is still exact
  s = e.update(rampState(0.2, false));          // 98 periods: restart, keeping the last rates
  EXPECT_EQ(e.counters().velocity_restarts, 1);
  EXPECT_NEAR(s.joint_velocity[0], 0.5, 1e-6);
  e.update(rampState(0.15, false));  // time went back
  EXPECT_EQ(e.counters().velocity_restarts, 2);
  SensedState nan_time = rampState(0.3, false);
  nan_time.time_s = std::nan("");
  e.update(nan_time);
  EXPECT_EQ(e.counters().velocity_restarts, 3);
}

TEST(StateEstimator, TakesPlausibleToeLineFixesAndRefusesOthers) {
  StateEstimator e;
  SensedState s = rampState(0.0, false);
  const double legs[kNumPhysicalJoints] = {0.2, 0.0, -0.2, 0.0, 0.0, 0.0};  // straight legs, toes level at pitch 0
  for (int j = 0; j < kNumPhysicalJoints; ++j) s.joint_position[j] = legs[j];
  s.foot_contact[kLeftLeg] = s.foot_contact[kRightLeg] = true;
  e.reset(s, kLeftLeg);  // both feet down: fixed at once, the IMU's 0.02 rad is the offset
  EXPECT_EQ(e.counters().toe_line_fixes, 1);
  EXPECT_NEAR(e.pitchFilter().pitch(), 0.0, 1e-3);
  Vec7<double> q = Vec7<double>::Zero();
  q[kStanceHip] = 0.2;
  q[kSwingHip] = -0.2;
  q[kSwingKnee] = 1.2;  // the swing toe far above the stance toe: not both on the ground
  q[kTorsoPitch] = e.pitchFilter().pitch();
  EXPECT_FALSE(e.touchdownFix(q));
  EXPECT_EQ(e.counters().toe_line_refused, 1);
}

// A gait's start (its post-impact fixed point) as the sensors show it: the stance switch closed,
// the new swing foot unloaded (its switch open, as on some ODE starts), the IMU `imu_error` off.
SensedState stepStart(const GaitParameters& g, double imu_error) {
  SensedState s;
  for (int c = 0; c < kNumActuated; ++c) s.joint_position[physicalIndex(c, kLeftLeg)] = g.fixed_point[c];
  s.has_joint_velocity = false;  // a robot's raw stream: the pitch is estimated
  s.torso_pitch = g.fixed_point[kTorsoPitch] + imu_error;
  s.foot_contact[kLeftLeg] = true;
  return s;
}

// Arming starts a step: at a step's start the toes are level though the swing switch reads open,
// and the toe line fixes the pitch at once (docs/estimation.md, "Start-up"); without it the first
// step walked on the IMU's mounting offset (robot seeds 4 and 6 fell in step 1).
TEST(StateEstimator, ArmingAtAStepsStartFixesThePitchWithTheSwingSwitchOpen) {
  for (int k = 0; k < gains::kGaitCount; ++k) {
    const GaitParameters& g = gains::kGaits[k];
    const double pitch = g.fixed_point[kTorsoPitch];
    StateEstimator e;
    SensedState s = stepStart(g, 0.02);
    Vec7<double> q = Eigen::Map<const Vec7<double>>(g.fixed_point);
    ASSERT_LT(swingToeAtZeroPitch(q)[0], 0.0) << k;  // the new swing toe behind the stance toe
    const SensedState out = e.reset(s, kLeftLeg);
    EXPECT_EQ(e.counters().toe_line_fixes, 1) << k;
    EXPECT_NEAR(out.torso_pitch, pitch, 1e-6) << k;
    // Standing still, the IMU's 0.02 rad is the mounting offset, and the pitch stays.
    for (int i = 1; i <= 200; ++i) {
      s.time_s = i * 1e-3;
      e.update(s);
    }
    EXPECT_NEAR(e.pitchFilter().pitch(), pitch, 1e-5) << k;
    EXPECT_NEAR(e.pitchFilter().mountingOffset(), 0.02, 1e-5) << k;
  }
}

TEST(StateEstimator, ArmingElsewhereKeepsTheImuPitch) {
  const GaitParameters& g = gains::kGaits[0];
  // The swing toe ahead of the stance toe with its switch open: a step's end (or mid-air), not a start.
  SensedState ahead = stepStart(g, 0.02);
  ahead.joint_position[physicalIndex(kSwingHip, kLeftLeg)] = -0.6;
  Vec7<double> q = Vec7<double>::Zero();
  for (int c = 0; c < kNumActuated; ++c) q[c] = ahead.joint_position[physicalIndex(c, kLeftLeg)];
  ASSERT_GT(swingToeAtZeroPitch(q)[0], 0.0);
  StateEstimator e;
  EXPECT_EQ(e.reset(ahead, kLeftLeg).torso_pitch, ahead.torso_pitch);
  EXPECT_EQ(e.counters().toe_line_fixes, 0);
  EXPECT_EQ(e.counters().toe_line_refused, 0);
  // No foot down: nothing to fix on.
  SensedState flying = stepStart(g, 0.02);
  flying.foot_contact[kLeftLeg] = false;
  StateEstimator f;
  EXPECT_EQ(f.reset(flying, kLeftLeg).torso_pitch, flying.torso_pitch);
  EXPECT_EQ(f.counters().toe_line_fixes, 0);
  // A start the IMU contradicts by more than a fix may jump (the IMU 0.2 rad off): refused, counted.
  StateEstimator r;
  r.reset(stepStart(g, 0.2), kLeftLeg);
  EXPECT_EQ(r.counters().toe_line_fixes, 0);
  EXPECT_EQ(r.counters().toe_line_refused, 1);
}

}  // namespace
}  // namespace biped
