// Walking on compliant gears (issue 20, the harsh profile's actuator-dynamics group): the rotor
// on a spring of 1e4-3e4 N m/rad is a 17-30 Hz mode that the link-side derivative term does not
// damp; every walk fell within two steps. With the motor-side encoders the control law damps on
// the motors' rates (collocated damping, docs/estimation.md) and walks. The same robots without
// the motor encoders still fall, so the test shows what the motor encoders buy. And the supervisor
// on those gears: the nearest controller from step 6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gait_library.h"
#include "walk/walk_session.h"

namespace biped {
namespace {

walk::WalkResult walkGears(unsigned groups, std::uint64_t seed, double payload_kg, bool motor_encoders, int steps) {
  walk::WalkOptions o;
  o.plant = "ode";
  o.payload = plant::PayloadSchedule(payload_kg);
  o.steps = steps;
  o.supervisor.mode = SupervisorMode::kBracket;
  sim::RobotProfileOptions robot;
  robot.profile = "custom";
  robot.groups = groups;
  robot.seed = seed;
  robot.levels.motor_encoders = motor_encoders;
  o.robot = sim::drawRobotProfile(robot);
  return walk::runWalk(gains::kGaits, gains::kGaitCount, o);
}

// Seeds and masses chosen before any tuning (in no document, outside the sweeps' 9101-9108 and
// the draws' 9200-9999).
TEST(GearCompliance, ActuatorDynamicsWalksWithMotorEncoders) {
  for (const auto& [seed, payload] : {std::pair<std::uint64_t, double>{7311, 0.17}, {7342, 0.33}}) {
    const walk::WalkResult r = walkGears(sim::kGroupActuatorDynamics, seed, payload, true, 24);
    std::printf("actuator-dynamics seed %llu at %.0f g: %d steps%s%s\n", static_cast<unsigned long long>(seed),
                payload * 1e3, r.steps_completed, r.fell ? ", fell: " : "", r.fell ? r.fall_reason.c_str() : "");
    EXPECT_FALSE(r.fell) << seed << ": " << r.fall_reason;
    EXPECT_GE(r.steps_completed, 20) << seed;
    // The supervisor sees the rotors' momentum (walking_controller.cpp): from step 6 the nearest
    // library controller, p_hat within 8 g in median. Measured: 3.6 and 1.8 g; with the rigid
    // model's momentum (before) 15 and 12 g, and 7342 on the 300 g controller throughout.
    std::vector<double> errors;
    for (const walk::StepReport& s : r.steps) {
      if (s.k < 5) continue;
      EXPECT_NEAR(s.controller_payload_kg, std::round(payload / 0.05) * 0.05, 1e-9) << seed << " step " << s.k;
      if (s.p_hat_kg >= 0) errors.push_back(std::abs(s.p_hat_kg - payload));
    }
    ASSERT_FALSE(errors.empty());
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    std::printf("  median |p_hat - p*| from step 6: %.1f g\n", 1e3 * errors[errors.size() / 2]);
    EXPECT_LT(errors[errors.size() / 2], 0.008) << seed;
  }
}

TEST(GearCompliance, WithoutMotorEncodersTheSameRobotsFall) {
  for (const auto& [seed, payload] : {std::pair<std::uint64_t, double>{7311, 0.17}, {7342, 0.33}}) {
    const walk::WalkResult r = walkGears(sim::kGroupActuatorDynamics, seed, payload, false, 24);
    EXPECT_TRUE(r.fell) << seed << ": the link-side damping alone should still fall on compliant gears";
  }
}

// The whole harsh robot on compliant gears, one robot chosen before any tuning.
TEST(GearCompliance, HarshRobotWalksWithMotorEncoders) {
  const walk::WalkResult r = walkGears(sim::kAllGroups | sim::kHarshGroups, 7377, 0.21, true, 24);
  std::printf("harsh seed 7377 at 210 g: %d steps%s%s\n", r.steps_completed, r.fell ? ", fell: " : "",
              r.fell ? r.fall_reason.c_str() : "");
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_GE(r.steps_completed, 20);
}

}  // namespace
}  // namespace biped
