// The firmware's state estimator on synthetic streams: which mode it is in, gaps between states,
// time going back, and the toe-line fixes it takes and refuses.
#include <gtest/gtest.h>

#include "estimation/state_estimator.h"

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

}  // namespace
}  // namespace biped
