// What an arming keeps of the running estimate (issue 20's review): the IMU mounting offset and
// the gyro bias are constants of the robot, the joint velocities of a moving robot are not zero,
// the pitch source is decided once per arming, and a robot that knows its offset takes no toe
// line from a swing foot that may be in the air. Each test failed before its fix.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/stance_tracker.h"
#include "estimation/state_estimator.h"
#include "estimation/toe_line_pitch.h"
#include "gait_library.h"
#include "sensing/joint_map.h"

namespace biped {
namespace {

// A gait's start as the raw sensors show it: the stance switch closed, the swing switch open,
// no joint velocities on the stream, the IMU `imu_error` off the true pitch.
SensedState stepStart(const GaitParameters& g, double imu_error) {
  SensedState s;
  for (int c = 0; c < kNumActuated; ++c) s.joint_position[physicalIndex(c, kLeftLeg)] = g.fixed_point[c];
  s.has_joint_velocity = false;
  s.torso_pitch = g.fixed_point[kTorsoPitch] + imu_error;
  s.foot_contact[kLeftLeg] = true;
  return s;
}

// Stands at a step's start for 0.2 s: the start's toe line and the IMU pin the offset.
void standAndLearn(StateEstimator& e, SensedState& s) {
  e.reset(s, kLeftLeg);
  for (int i = 1; i <= 200; ++i) {
    s.time_s = i * 1e-3;
    e.update(s);
  }
}

// Before: each reset started the offset at zero with its full range, so a re-arming on a state
// with no toe line walked on the raw IMU pitch again (0.02 rad off here).
TEST(ArmingEstimate, KeepsTheMountingOffsetAndGyroBiasAcrossArmings) {
  const GaitParameters& g = gains::kGaits[0];
  StateEstimator e;
  SensedState s = stepStart(g, 0.02);
  standAndLearn(e, s);
  ASSERT_NEAR(e.pitchFilter().mountingOffset(), 0.02, 1e-4);
  const double offset_sigma = e.pitchFilter().offsetSigma();
  // Re-armed a second later (the estimate did not follow: cold), with no foot down.
  SensedState later = s;
  later.time_s = 1.2;
  later.foot_contact[kLeftLeg] = false;
  const SensedState out = e.reset(later, kLeftLeg);
  EXPECT_NEAR(e.pitchFilter().mountingOffset(), 0.02, 1e-4);
  EXPECT_NEAR(e.pitchFilter().offsetSigma(), offset_sigma, 1e-12);
  EXPECT_NEAR(out.torso_pitch, g.fixed_point[kTorsoPitch], 1e-4);  // the IMU less the known offset
}

// Before: a reset restarted the velocity filter at rest, so a robot re-armed while moving had
// zero joint velocities (and the derivative terms kicked).
TEST(ArmingEstimate, ContinuesTheVelocitiesOfARobotThatMoves) {
  StateEstimator e;
  SensedState s;
  s.has_joint_velocity = false;
  s.foot_contact[kLeftLeg] = true;
  for (int i = 0; i <= 100; ++i) {
    s.time_s = i * 1e-3;
    for (int j = 0; j < kNumPhysicalJoints; ++j) s.joint_position[j] = 0.5 * s.time_s * (j + 1);
    if (i == 0) {
      e.reset(s, kLeftLeg);
    } else {
      e.observe(s);  // disarmed: the firmware core feeds every state
    }
  }
  s.time_s = 0.101;
  for (int j = 0; j < kNumPhysicalJoints; ++j) s.joint_position[j] = 0.5 * s.time_s * (j + 1);
  const SensedState out = e.reset(s, kLeftLeg);
  for (int j = 0; j < kNumPhysicalJoints; ++j) EXPECT_NEAR(out.joint_velocity[j], 0.5 * (j + 1), 1e-6) << j;
  EXPECT_EQ(e.counters().warm_starts, 1);
}

// Before: --estimation auto was decided per state, so a stream whose velocity flag flipped
// switched the pitch source (IMU output or the filter) mid-step.
TEST(ArmingEstimate, LatchesThePitchSourceAtArming) {
  const GaitParameters& g = gains::kGaits[0];
  StateEstimator e;
  SensedState s = stepStart(g, 0.02);
  e.reset(s, kLeftLeg);
  ASSERT_TRUE(e.estimatingPitch());
  s.has_joint_velocity = true;  // the flag flips
  for (int i = 1; i <= 5; ++i) {
    s.time_s = i * 1e-3;
    const SensedState out = e.update(s);
    EXPECT_TRUE(e.estimatingPitch());
    EXPECT_NEAR(out.torso_pitch, g.fixed_point[kTorsoPitch], 2e-3);  // the estimate, not the IMU's +0.02
  }
  EXPECT_EQ(e.counters().source_flag_changes, 5);
}

// Before: a re-arming mid-step with the swing toe behind the stance toe took the toe line (which
// assumes both toes on the ground) although the swing foot was 5 cm up: a pitch error of tens of
// mrad. A robot that knows its offset keeps it instead.
TEST(ArmingEstimate, TakesNoToeLineFromASwingFootInTheAirOnceTheOffsetIsKnown) {
  const GaitParameters& g = gains::kGaits[0];
  StateEstimator e;
  SensedState s = stepStart(g, 0.02);
  standAndLearn(e, s);
  ASSERT_LE(e.pitchFilter().offsetSigma(), StateEstimator::kKnownOffsetSigma_rad);
  const std::int64_t fixes = e.counters().toe_line_fixes;
  SensedState midstep = s;
  midstep.time_s = 2.0;
  midstep.joint_position[physicalIndex(kSwingKnee, kLeftLeg)] += 0.5;  // the swing shank folded up
  Vec7<double> q = Vec7<double>::Zero(), qd;
  StanceTracker(kLeftLeg).toModel(midstep, q, qd);
  q[kTorsoPitch] = g.fixed_point[kTorsoPitch];
  ASSERT_LT(swingToeAtZeroPitch(q)[0], 0.0);  // still behind the stance toe
  const SensedState out = e.reset(midstep, kLeftLeg);
  EXPECT_EQ(e.counters().toe_line_fixes, fixes);
  EXPECT_NEAR(out.torso_pitch, g.fixed_point[kTorsoPitch], 1e-3);
}

// Both switches open and the offset unknown: no absolute pitch reference (the firmware core then
// refuses to arm, test_firmware_safety); with the offset known, or a foot down at a step's
// start, there is one.
TEST(ArmingEstimate, KnowsWhenThereIsAnAbsolutePitchReference) {
  const GaitParameters& g = gains::kGaits[0];
  SensedState lowered = stepStart(g, 0.02);
  lowered.foot_contact[kLeftLeg] = false;
  StateEstimator unknown;
  EXPECT_FALSE(unknown.hasPitchReference(lowered, kLeftLeg));
  EXPECT_TRUE(unknown.hasPitchReference(stepStart(g, 0.02), kLeftLeg));
  EstimationSettings commissioned;
  commissioned.pitch.offset_known = true;
  commissioned.pitch.known_offset_rad = 0.02;
  commissioned.pitch.known_offset_sigma = 0.002;
  EXPECT_TRUE(StateEstimator(commissioned).hasPitchReference(lowered, kLeftLeg));
  SensedState measured = lowered;
  measured.has_joint_velocity = true;  // auto: the ideal stream's IMU pitch is trusted
  EXPECT_TRUE(unknown.hasPitchReference(measured, kLeftLeg));
}

}  // namespace
}  // namespace biped
