// Commissioning the harsh robot on flat ground (docs/estimation.md, "The harsh robot,
// commissioned"): its estimate's bias changes with the load (the grasp off the hand point, the soft
// ground), so calibration walks at two loads give the bias at zero load and a gain, and the
// calibration's step-to-step spread a mean over settled windows. The procedure sees only the
// firmware's estimate and commands. Robot seed 424250 is used by no sweep or document.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "commissioning/commissioning.h"
#include "gait_library.h"
#include "tools/walk_estimate_error.h"

namespace biped {
namespace {

// Through the calibrations' means: the bias at zero load, the gain, their sigmas.
TEST(CommissionHarsh, BiasAndGainThroughTheCalibrations) {
  RobotIdentity id;
  std::string error;
  std::vector<commission::CommissionResult::Calibration> c = {{0.1, 0.08, 0.004, 0.016}, {0.3, 0.12, 0.004, 0.016}};
  ASSERT_TRUE(commission::setEstimateGain(c, id, error)) << error;
  EXPECT_NEAR(id.payload_gain, 1.2, 1e-12);
  EXPECT_NEAR(id.payload_bias_kg, 0.06, 1e-12);
  EXPECT_NEAR(id.payload_gain_sigma, std::sqrt(2.0) * 0.004 / 0.2, 1e-12);
  EXPECT_NEAR(id.payload_bias_sigma_kg, std::hypot(1.5 * 0.004, 0.5 * 0.004), 1e-12);
  EXPECT_FALSE(commission::setEstimateGain({c[0]}, id, error));
  EXPECT_FALSE(commission::setEstimateGain({c[0], c[0]}, id, error));
  EXPECT_EQ(commission::averageWindowsFor(0.003, 0.004), 1);
  EXPECT_EQ(commission::averageWindowsFor(0.006, 0.004), 3);
  EXPECT_EQ(commission::averageWindowsFor(0.017, 0.004), 8);
}

// Mean p_hat - p from step 6 of a walk carrying `kg` with the supervisor.
double walkBias(const walk::WalkOptions& base, const RobotIdentity* robot, double kg, int steps) {
  walk::WalkOptions o = base;
  o.payload = plant::PayloadSchedule(kg);
  o.steps = steps;
  o.robot_identity = robot;
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  return test::meanEstimateError(r, kg);
}

// A harsh robot on flat ground: the commissioning walks walk, the file is within bounds, and with
// it the estimate is unbiased at two loads other than the calibrations', where without it the bias
// differs between them (the gain).
TEST(CommissionHarsh, FlatHarshRobotIsCommissionedWithAGain) {
  sim::RobotProfileOptions p;
  p.profile = "harsh";
  p.groups = sim::kAllGroups | sim::kHarshGroups;
  p.seed = 424250;
  p.levels.ground_slope_fixed = true;  // --ground-slope-deg 0 --ground-step-m 0
  p.levels.ground_slope_deg = 0.0;
  p.levels.ground_step_given = true;
  p.levels.ground_step_m = 0.0;
  commission::CommissionSettings s;
  s.walk.plant = "ode";
  s.walk.robot = sim::drawRobotProfile(p);
  s.walk.supervisor.mode = SupervisorMode::kBracket;
  s.calibration_kg = {0.1, 0.3};
  s.average_windows = 0;  // auto
  s.steps = 50;
  commission::CommissionResult r;
  std::string error;
  ASSERT_TRUE(commission::commissionRobot(s, r, error)) << error;
  const RobotIdentity& id = r.fit.contents.identity;
  EXPECT_TRUE(checkPhysicalBounds(r.fit.contents, error)) << error;
  ASSERT_EQ(r.calibrations.size(), 2u);
  std::printf(
      "calibrations: %+.1f g at 100 g, %+.1f g at 300 g (spread %.1f, %.1f g); bias %+.1f g, gain %.3f "
      "(sigma %.3f), mean of %d windows\n",
      1e3 * r.calibrations[0].mean_error_kg, 1e3 * r.calibrations[1].mean_error_kg, 1e3 * r.calibrations[0].spread_kg,
      1e3 * r.calibrations[1].spread_kg, 1e3 * id.payload_bias_kg, id.payload_gain, id.payload_gain_sigma,
      id.estimate_average_windows);
  EXPECT_GT(std::abs(id.payload_gain - 1.0), 2.0 * id.payload_gain_sigma) << "this robot's bias changes with the load";
  EXPECT_GT(id.estimate_average_windows, 1);
  const double before_low = walkBias(s.walk, nullptr, 0.07, 40), before_high = walkBias(s.walk, nullptr, 0.27, 40);
  const double after_low = walkBias(s.walk, &id, 0.07, 40), after_high = walkBias(s.walk, &id, 0.27, 40);
  std::printf("payload estimate bias: at 70 g %+.1f -> %+.1f g, at 270 g %+.1f -> %+.1f g\n", 1e3 * before_low,
              1e3 * after_low, 1e3 * before_high, 1e3 * after_high);
  EXPECT_LT(std::abs(after_low), 0.008);
  EXPECT_LT(std::abs(after_high), 0.008);
  EXPECT_GT(std::abs(before_high - before_low), 0.015);
}

}  // namespace
}  // namespace biped
