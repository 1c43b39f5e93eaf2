// The ground-slope estimate (estimation/ground_slope.h): it converges on a slope the toe line keeps
// showing, refuses a single outlier, follows a lasting change after the gate opens, and in the
// state estimator keeps the torso pitch right on a slope where the level assumption tilts it by
// the slope (the cause of the uphill falls in issue 20).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "estimation/ground_slope.h"
#include "estimation/state_estimator.h"
#include "estimation/toe_line_pitch.h"

namespace biped {
namespace {

constexpr double kToeVar = 2e-4 * 2e-4;
constexpr double kPitchVar = 2e-4 * 2e-4;

TEST(GroundSlope, ConvergesRefusesAnOutlierAndFollowsALastingChange) {
  GroundSlopeSettings s;
  s.enabled = true;
  GroundSlope g(s);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(g.update(0.035, kPitchVar, kToeVar));
  EXPECT_NEAR(g.slope(), 0.035, 1e-3);
  const double before = g.slope();
  EXPECT_FALSE(g.update(0.035 + 0.3, kPitchVar, kToeVar));  // one toe on a stone
  EXPECT_EQ(g.slope(), before);
  int refused = 0;
  for (int k = 0; k < 8; ++k) refused += g.update(-0.035, kPitchVar, kToeVar) ? 0 : 1;  // a 4 degree change
  EXPECT_LE(refused, 3);
  EXPECT_NEAR(g.slope(), -0.035, 2e-3);
  EXPECT_FALSE(g.update(std::nan(""), kPitchVar, kToeVar));
}

// Straight legs, both toes level at zero pitch: the toe line reads 0 whatever the torso does.
Vec7<double> levelToes() {
  Vec7<double> q = Vec7<double>::Zero();
  q[kStanceHip] = 0.2;
  q[kSwingHip] = -0.2;
  return q;
}

// Estimated pitch with the IMU offset known (0.01 rad, as commissioned) and `ground` as the toe
// line's ground model.
EstimationSettings knownOffsetSettings(const char* ground) {
  EstimationSettings es;
  es.mode = EstimationMode::kEstimated;
  es.pitch.offset_known = true;
  es.pitch.known_offset_rad = 0.01;
  es.pitch.known_offset_sigma = 0.002;
  EXPECT_TRUE(parseGroundSlope(ground, es.slope));
  return es;
}

// The IMU shows the torso at `pitch` plus the known offset; at every touchdown the toe line reads
// `pitch + slope` (the toes stand on the slope). Returns the estimate's pitch error at the end.
double pitchErrorOnSlope(const char* ground, double slope, GroundSlope* out = nullptr,
                         EstimatorCounters* counters = nullptr) {
  StateEstimator e(knownOffsetSettings(ground));
  const double toe_line = toeLinePitch(levelToes());
  const double pitch = toe_line - slope;
  SensedState s;
  s.has_joint_velocity = false;
  s.torso_pitch = pitch + 0.01;
  s.foot_contact[kLeftLeg] = true;
  e.reset(s, kLeftLeg);
  int tick = 0;
  for (int step = 0; step < 12; ++step) {
    for (int k = 0; k < 400; ++k) {
      s.time_s = 1e-3 * ++tick;
      e.update(s);
    }
    Vec7<double> q = levelToes();
    q[kTorsoPitch] = e.pitchFilter().pitch();
    e.touchdownFix(q);
  }
  if (out) *out = e.groundSlope();
  if (counters) *counters = e.counters();
  return e.pitchFilter().pitch() - pitch;
}

TEST(GroundSlope, KeepsThePitchRightOnASlopeWhereTheLevelToeLineTiltsIt) {
  for (double slope : {0.035, -0.05, 0.0}) {
    const double level = pitchErrorOnSlope("level", slope);
    GroundSlope g;
    const double estimated = pitchErrorOnSlope("estimate", slope, &g);
    EXPECT_NEAR(estimated, 0.0, 1.5e-3) << slope;
    EXPECT_NEAR(g.slope(), slope, 2e-3) << slope;
    // The level assumption puts the slope into the pitch (most of it: the known offset's sigma
    // lets the offset take a little).
    if (slope != 0.0) {
      EXPECT_GT(std::abs(level), 0.5 * std::abs(slope)) << slope;
    }
  }
}

// auto takes the slope off the toe line only beyond the level band (0.5 degrees):
// on a slope it is the estimate's pitch; inside the band it is the level fix, bit for bit.
TEST(GroundSlope, AutoIsTheEstimateOnASlopeAndTheLevelFixInsideTheBand) {
  for (double slope : {0.035, -0.05}) {
    GroundSlope g;
    const double automatic = pitchErrorOnSlope("auto", slope, &g);
    EXPECT_NEAR(automatic, 0.0, 1.5e-3) << slope;
    EXPECT_NEAR(g.slope(), slope, 2e-3) << slope;
    EXPECT_TRUE(g.applies()) << slope;
  }
  for (double slope : {0.0, 0.004, -0.006}) {
    GroundSlope g;
    EstimatorCounters c;
    const double automatic = pitchErrorOnSlope("auto", slope, &g, &c);
    EXPECT_EQ(automatic, pitchErrorOnSlope("level", slope)) << slope;
    EXPECT_FALSE(g.applies()) << slope;
    EXPECT_EQ(c.slope_updates, 0) << slope;
  }
}

// Level ground for some steps (the slope's prior shrinks there), then a ramp: the torso keeps its
// pitch, the toe line reads it plus the ramp's slope, and the ramp's first toe line is beyond the
// filter's 5-sigma gate. auto refuses it, as estimate does, instead of taking it as level, which
// would put the whole slope into the pitch (it felled realistic robot 13811 at +3 degrees at
// step 5 before). Returns the largest pitch error after a touchdown on the ramp, and its slope.
double worstPitchErrorOntoARamp(const char* ground, int level_steps, double* ramp_slope) {
  StateEstimator e(knownOffsetSettings(ground));
  Vec7<double> level = levelToes(), ramp = levelToes();
  level[kStanceHip] += 0.06;  // the legs turned against the torso: the toes' line turns with them
  level[kSwingHip] += 0.06;
  const double pitch = toeLinePitch(level);  // the torso's, throughout
  *ramp_slope = toeLinePitch(ramp) - pitch;
  SensedState s;
  s.has_joint_velocity = false;
  s.torso_pitch = pitch + 0.01;
  s.foot_contact[kLeftLeg] = true;
  e.reset(s, kLeftLeg);
  int tick = 0;
  double worst = 0.0;
  for (int step = 0; step < level_steps + 6; ++step) {
    for (int k = 0; k < 400; ++k) {
      s.time_s = 1e-3 * ++tick;
      e.update(s);
    }
    Vec7<double> q = step < level_steps ? level : ramp;
    q[kTorsoPitch] = e.pitchFilter().pitch();
    e.touchdownFix(q);
    if (step >= level_steps) worst = std::max(worst, std::abs(e.pitchFilter().pitch() - pitch));
  }
  return worst;
}

TEST(GroundSlope, AutoRefusesARampsFirstToeLineInsteadOfTakingItAsLevel) {
  double slope = 0.0;
  EXPECT_LT(worstPitchErrorOntoARamp("auto", 6, &slope), 0.01);
  EXPECT_GT(std::abs(slope), 0.055);
  EXPECT_LT(worstPitchErrorOntoARamp("estimate", 6, &slope), 0.01);
  EXPECT_GT(worstPitchErrorOntoARamp("level", 6, &slope), 0.5 * std::abs(slope));  // what a level fix does
}

TEST(GroundSlope, LevelByDefaultAndParsesItsOption) {
  const GroundSlopeSettings defaults = EstimationSettings{}.slope;
  EXPECT_FALSE(defaults.enabled);
  EXPECT_STREQ(groundSlopeName(defaults), "level");
  GroundSlopeSettings s;
  EXPECT_TRUE(parseGroundSlope("level", s));
  EXPECT_FALSE(s.enabled);
  EXPECT_STREQ(groundSlopeName(s), "level");
  EXPECT_TRUE(parseGroundSlope("estimate", s));
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.apply_above_rad, 0.0);
  EXPECT_STREQ(groundSlopeName(s), "estimate");
  EXPECT_TRUE(parseGroundSlope("auto", s));
  EXPECT_STREQ(groundSlopeName(s), "auto");
  EXPECT_FALSE(parseGroundSlope("tilted", s));
  EXPECT_STREQ(groundSlopeName(s), "auto");  // a refused value changes nothing
}

}  // namespace
}  // namespace biped
