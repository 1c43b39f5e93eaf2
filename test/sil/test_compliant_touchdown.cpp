// Touchdowns on compliant gears (issue 20, point 3; docs/estimation.md, "Collocated damping"): the
// realistic robot with the harsh profile's actuator dynamics (gear springs, backlash, stiction,
// motor-side encoders). Through a gear spring the rotors keep their rates while the impact makes
// the links' jump, the gear mode rings, and the derivative term on the motors' rates asked 150 N m
// for it at every touchdown (every peak 5-7.6 times the ideal robot's). Bounded collocated damping
// (EstimationSettings::motor_damping_bound_fraction, off by default: harsh robots fall downhill
// with it) keeps the touchdowns well below the limit; the law before (fraction 0) shows the spike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "gait_library.h"
#include "walk/walk_session.h"

namespace biped {
namespace {

walk::WalkResult walkOde(double payload_kg, std::uint64_t robot_seed, bool compliant, double bound_fraction) {
  walk::WalkOptions o;
  o.plant = "ode";
  o.payload = plant::PayloadSchedule(payload_kg);
  o.steps = 16;
  o.supervisor.mode = SupervisorMode::kBracket;
  if (compliant) {
    sim::RobotProfileOptions robot;
    robot.profile = "custom";
    robot.groups = sim::kAllGroups | sim::kGroupActuatorDynamics;
    robot.seed = robot_seed;
    o.robot = sim::drawRobotProfile(robot);
  }
  o.estimation.motor_damping_bound_fraction = bound_fraction;
  return walk::runWalk(gains::kGaits, gains::kGaitCount, o);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Seeds and masses chosen before looking (a range no document used). Measured: seed 14021 at
// 170 g, median 1.28, worst 1.38 (unbounded 7.45, 7.67); 14022 at 290 g, median 1.88, worst 2.45,
// every other touchdown above 2 (one leg's gears; unbounded 7.55, 7.61). Not yet issue 20's 1.5.
TEST(CompliantTouchdown, BoundedDampingKeepsTouchdownsOffTheTorqueLimit) {
  const double bound = EstimationSettings::kBoundedMotorDampingFraction;
  for (const auto& [seed, payload] : {std::pair<std::uint64_t, double>{14021, 0.17}, {14022, 0.29}}) {
    const walk::WalkResult ideal = walkOde(payload, 0, false, bound);
    const walk::WalkResult bounded = walkOde(payload, seed, true, bound);
    const walk::WalkResult unbounded = walkOde(payload, seed, true, 0.0);
    ASSERT_FALSE(ideal.fell || bounded.fell || unbounded.fell) << seed;
    std::vector<double> ratio, ratio_before;
    const std::size_t n = std::min({ideal.steps.size(), bounded.steps.size(), unbounded.steps.size()});
    for (std::size_t k = 1; k < n; ++k) {
      const double reference = ideal.steps[k].touchdown_peak_torque_Nm;
      ratio.push_back(bounded.steps[k].touchdown_peak_torque_Nm / reference);
      ratio_before.push_back(unbounded.steps[k].touchdown_peak_torque_Nm / reference);
      EXPECT_LE(bounded.steps[k].touchdown_peak_torque_Nm, 3.0 * reference) << "seed " << seed << " touchdown " << k;
      EXPECT_LT(bounded.steps[k].touchdown_peak_torque_Nm, 100.0) << "seed " << seed << " touchdown " << k;
    }
    std::printf("robot seed %llu at %.0f g: touchdown peak / ideal median %.2f max %.2f (unbounded: %.2f, %.2f)\n",
                static_cast<unsigned long long>(seed), payload * 1e3, median(ratio),
                *std::max_element(ratio.begin(), ratio.end()), median(ratio_before),
                *std::max_element(ratio_before.begin(), ratio_before.end()));
    EXPECT_GT(median(ratio_before), 5.0) << "the unbounded law should still show the spike";
  }
}

// Why the bound is off by default: the first part of a step is where a robot walking downhill
// brakes, and the bounded derivative term cannot. Harsh robot 13168 at 396 g on -3 degrees (the
// robot of docs/estimation.md, "Collocated damping"): unbounded it walks (163.6 J/step), bounded
// it fell at step 1.
TEST(CompliantTouchdown, BoundedDampingFallsDownhillWhereTheLinearLawWalks) {
  auto walk = [](double bound) {
    walk::WalkOptions o;
    o.plant = "ode";
    o.payload = plant::PayloadSchedule(0.396);
    o.steps = 12;
    o.supervisor.mode = SupervisorMode::kBracket;
    sim::RobotProfileOptions robot;
    robot.profile = "harsh";
    robot.groups = sim::kAllGroups | sim::kHarshGroups;
    robot.seed = 13168;
    robot.levels.ground_slope_fixed = true;
    robot.levels.ground_slope_deg = -3.0;
    robot.levels.ground_step_given = true;
    robot.levels.ground_step_m = 0.0;
    o.robot = sim::drawRobotProfile(robot);
    o.estimation.motor_damping_bound_fraction = bound;
    return walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  };
  EXPECT_EQ(EstimationSettings{}.motor_damping_bound_fraction, 0.0) << "off by default";
  const walk::WalkResult linear = walk(0.0);
  const walk::WalkResult bounded = walk(EstimationSettings::kBoundedMotorDampingFraction);
  std::printf("harsh 13168 at 396 g, -3 deg: unbounded %d steps%s, bounded %d steps%s\n", linear.steps_completed,
              linear.fell ? " (fell)" : "", bounded.steps_completed, bounded.fell ? " (fell)" : "");
  EXPECT_FALSE(linear.fell) << linear.fall_reason;
  EXPECT_TRUE(bounded.fell) << "the bound now walks downhill: docs/estimation.md's reason to keep it off is gone";
}

}  // namespace
}  // namespace biped
