// The supervisor in closed loop on the reference plant: the paper's binary search sequence,
// bracket convergence, out-of-range payloads, random switching and re-adaptation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gait_library.h"
#include "support/sanitizer_scale.h"
#include "walk/walk_session.h"

namespace biped {
namespace {

walk::WalkResult walkWith(SupervisorMode mode, double payload, int steps) {
  walk::WalkOptions o;
  o.steps = steps;
  o.payload = plant::PayloadSchedule(payload);
  o.supervisor.mode = mode;
  return walk::runWalk(gains::kGaits, gains::kGaitCount, o);
}

// As a set, in grams (the paper lists sets; the order within one follows the monitoring signals).
std::vector<double> grams(const std::vector<double>& kg) {
  std::vector<double> g;
  for (double v : kg) g.push_back(std::round(v * 1000));
  std::sort(g.begin(), g.end());
  return g;
}

TEST(SupervisorWalk, BinarySearchSequenceFor250g) {
  const walk::WalkResult r = walkWith(SupervisorMode::kBinary, 0.25, 6);
  ASSERT_FALSE(r.fell) << r.fall_reason;
  const std::vector<std::vector<double>> expected = {{0, 200, 400},   {200, 300, 400}, {200, 250, 300},
                                                     {200, 250, 300}, {200, 250, 300}, {200, 250, 300}};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(grams(r.steps[k].estimator_set_kg), expected[k]) << "step " << k + 1;
  EXPECT_NEAR(r.steps[5].p_hat_kg, 0.25, 1e-12);
}

TEST(SupervisorWalk, BracketConvergesWithinThreeSteps) {
  for (double p : {0.0, 0.037, 0.16, 0.25, 0.333, 0.4}) {
    const walk::WalkResult r = walkWith(SupervisorMode::kBracket, p, 8);
    ASSERT_FALSE(r.fell) << p << " kg: " << r.fall_reason;
    // The controller chosen after step 3 is used from step 4 on and stays.
    const int expected = r.steps[3].controller_index;
    for (int k = 3; k < 8; ++k) EXPECT_EQ(r.steps[k].controller_index, expected) << p << " kg, step " << k + 1;
    EXPECT_LE(std::abs(r.steps[2].p_hat_kg - p), 0.025 + 1e-12) << p << " kg";
    EXPECT_LE(std::abs(gains::kGaits[expected].nominal_payload_kg - p), 0.025 + 1e-12) << p << " kg";
    std::printf("bracket %5.0f g: p_hat after steps 1-3: %g %g %g g\n", p * 1000, r.steps[0].p_hat_kg * 1000,
                r.steps[1].p_hat_kg * 1000, r.steps[2].p_hat_kg * 1000);
  }
}

TEST(SupervisorWalk, Bank401FindsTheMassWithinTwoGrams) {
  for (double p : {0.073, 0.226}) {
    const walk::WalkResult r = walkWith(SupervisorMode::kBank401, p, 3);
    ASSERT_FALSE(r.fell) << r.fall_reason;
    EXPECT_LE(std::abs(r.steps[0].p_hat_kg - p), 0.002 + 1e-12) << p << " kg: p_hat " << r.steps[0].p_hat_kg;
    EXPECT_EQ(r.steps[1].controller_index, gains::kGaitCount > 1 ? static_cast<int>(std::lround(p / 0.05)) : 0);
  }
}

TEST(SupervisorWalk, OutOfRangePayloadSaturatesAtTheEdge) {
  const walk::WalkResult r = walkWith(SupervisorMode::kBracket, 0.55, 8);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  ASSERT_GE(r.steps.size(), 4u);
  EXPECT_NEAR(r.steps.back().p_hat_kg, 0.4, 1e-12);
  EXPECT_TRUE(r.steps.back().at_edge);
  EXPECT_EQ(r.steps.back().controller_index, gains::kGaitCount - 1);
}

TEST(SupervisorWalk, RandomSwitchingDoesNotFall) {
  walk::WalkOptions o;
  o.steps = test::scaledCount(300, 40, 7);
  o.payload = plant::PayloadSchedule(0.123);
  o.supervisor.mode = SupervisorMode::kRandom;
  o.supervisor.random_seed = 7;
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_EQ(r.steps_completed, o.steps);
  int switches = 0;
  for (std::size_t k = 1; k < r.steps.size(); ++k)
    switches += r.steps[k].controller_index != r.steps[k - 1].controller_index;
  EXPECT_GT(switches, 2 * o.steps / 3);  // it really does switch
}

TEST(SupervisorWalk, BracketReadaptsToPayloadChanges) {
  walk::WalkOptions o;
  o.steps = 34;
  std::string error;
  ASSERT_TRUE(plant::PayloadSchedule::parse("0:0,10:0.3,25:0.05", o.payload, error)) << error;
  o.supervisor.mode = SupervisorMode::kBracket;
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  ASSERT_FALSE(r.fell) << r.fall_reason;
  // Steps are 0-based here: the payload changes at the start of step 10 and 25.
  for (int k = 14; k < 25; ++k) EXPECT_EQ(r.steps[k].controller_index, 6) << "step " << k;
  for (int k = 29; k < 34; ++k) EXPECT_EQ(r.steps[k].controller_index, 1) << "step " << k;
}

// A robot file's correction (commissioning): on the exact robot a file saying the estimate reads
// 50 g + 1.25 p makes a carried 300 g read (0.3 - 0.05) / 1.25 = 200 g, and the controller follows.
TEST(SupervisorWalk, RobotFileBiasAndGainMapTheEstimate) {
  RobotIdentity robot;
  robot.pinned[0] = robot.pinned[1] = pinnedMassDistribution();
  robot.payload_bias_kg = 0.05;
  robot.payload_gain = 1.25;
  walk::WalkOptions o;
  o.steps = 8;
  o.payload = plant::PayloadSchedule(0.3);
  o.supervisor.mode = SupervisorMode::kBracket;
  o.robot_identity = &robot;
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  ASSERT_FALSE(r.fell) << r.fall_reason;
  for (int k = 4; k < 8; ++k) {
    EXPECT_NEAR(r.steps[k].p_hat_kg, 0.2, 3e-3) << "step " << k;  // the parabola between grid points
    EXPECT_EQ(r.steps[k].controller_index, 4) << "step " << k;
  }
}

// The mean over settled windows (a robot file's average_windows) starts again when the search
// restarts: the payload changes of BracketReadaptsToPayloadChanges are followed as fast.
TEST(SupervisorWalk, AveragedEstimateStillReadapts) {
  RobotIdentity robot;
  robot.pinned[0] = robot.pinned[1] = pinnedMassDistribution();
  robot.payload_bias_kg = 0.01;  // the estimate reads 10 g heavy: 300 g reads 290, 50 g reads 40
  robot.estimate_average_windows = 8;
  walk::WalkOptions o;
  o.steps = 34;
  std::string error;
  ASSERT_TRUE(plant::PayloadSchedule::parse("0:0,10:0.3,25:0.05", o.payload, error)) << error;
  o.supervisor.mode = SupervisorMode::kBracket;
  o.robot_identity = &robot;
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  ASSERT_FALSE(r.fell) << r.fall_reason;
  for (int k = 14; k < 25; ++k) EXPECT_EQ(r.steps[k].controller_index, 6) << "step " << k;
  for (int k = 29; k < 34; ++k) EXPECT_EQ(r.steps[k].controller_index, 1) << "step " << k;
  EXPECT_NEAR(r.steps[22].p_hat_kg, 0.29, 2e-3);
}

}  // namespace
}  // namespace biped
