// The ODE plant's disturbances (sil/ode/disturbances.h: a push on the torso, a hole in the
// ground) and the order of the two sets of limits: the firmware's trips must fire while the
// plant's robot is still up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "commander/trips.h"
#include "walking/walking_controller.h"
#include "failure_limits.h"
#include "gait_library.h"
#include "ode/disturbances.h"
#include "ode/ode_plant.h"

namespace biped::sim {
namespace {

Vec7<double> fixedPointQ() { return Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point); }
Vec7<double> fixedPointQd() { return Eigen::Map<const Vec7<double>>(gains::kGaits[0].fixed_point + kNumCoords); }

TEST(FailureLimits, FirmwareTripsFireInsideThePlantsLimits) {
  const TripLimits trips;
  EXPECT_LT(trips.max_torso_pitch_rad, kPlantFailureLimits.max_torso_pitch_rad);
  EXPECT_GT(trips.min_hip_height_m, kPlantFailureLimits.min_hip_height_m);
  for (int r = 0; r < gains::kGaitCount; ++r)
    EXPECT_LT(trips.max_step_time_factor * gains::kGaits[r].step_duration_s, kPlantFailureLimits.max_step_duration_s)
        << "gait " << r;
  // Both plants take their defaults from the one set.
  const OdePlantOptions ode;
  EXPECT_EQ(ode.min_hip_height_m, kPlantFailureLimits.min_hip_height_m);
  EXPECT_EQ(ode.max_torso_pitch_rad, kPlantFailureLimits.max_torso_pitch_rad);
  EXPECT_EQ(ode.max_step_duration_s, kPlantFailureLimits.max_step_duration_s);
}

TEST(Disturbances, GroundIsAbsentOverTheHoleAndInItsPit) {
  PlantDisturbances d;
  EXPECT_TRUE(ode::groundUnder(d, 1.0));
  EXPECT_TRUE(ode::onOrBelowGround(d, Vec2<double>(1.0, -0.5)));  // no hole: every toe below is on the plane
  d.hole_start_m = 1.0;
  d.hole_width_m = 0.5;
  EXPECT_TRUE(ode::groundUnder(d, 0.999));
  EXPECT_FALSE(ode::groundUnder(d, 1.0));
  EXPECT_FALSE(ode::groundUnder(d, 1.499));
  EXPECT_TRUE(ode::groundUnder(d, 1.5));
  EXPECT_FALSE(ode::onOrBelowGround(d, Vec2<double>(1.2, -1e-6)));   // over the hole
  EXPECT_TRUE(ode::onOrBelowGround(d, Vec2<double>(0.5, -1e-6)));    // a landing beside it
  EXPECT_FALSE(ode::onOrBelowGround(d, Vec2<double>(0.5, 1e-6)));    // above the plane
  EXPECT_FALSE(ode::onOrBelowGround(d, Vec2<double>(0.99, -0.05)));  // down in the pit, under the edge
}

// Two plants with zero torque from the same start, one pushed: identical until the push, then
// the pushed hip moves the way of the force.
TEST(Disturbances, PushActsOnlyFromItsStartAndAlongItsForce) {
  for (double force : {200.0, -200.0}) {
    OdePlantOptions pushed_options;
    pushed_options.disturbances.push_start_s = 0.05;
    pushed_options.disturbances.push_duration_s = 0.05;
    pushed_options.disturbances.push_force_N = force;
    OdePlant plain(OdePlantOptions{}, nullptr), pushed(pushed_options, nullptr);
    plain.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
    pushed.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
    const MotorCommand zero{};
    plain.advanceHeld(zero, 0.05);
    pushed.advanceHeld(zero, 0.05);
    EXPECT_EQ(plain.hipPosition()[0], pushed.hipPosition()[0]);
    plain.advanceHeld(zero, 0.05);
    pushed.advanceHeld(zero, 0.05);
    const double dx = pushed.hipPosition()[0] - plain.hipPosition()[0];
    std::printf("push %+.0f N for 50 ms: hip %.2e m %s the unpushed one\n", force, std::abs(dx), dx > 0 ? "ahead of" : "behind");
    EXPECT_GT(dx * force, 0.0);
    EXPECT_GT(std::abs(dx), 1e-4);
  }
}

// Walking with the firmware's controller: no step lands in the hole, and the walk ends there.
TEST(Disturbances, NoStepLandsInTheHole) {
  OdePlantOptions o;
  o.disturbances.hole_start_m = 1.2;
  o.disturbances.hole_width_m = 0.6;
  o.fail_on_scuff = false;
  o.max_stance_slip_m = std::numeric_limits<double>::infinity();
  OdePlant plant(o, nullptr);
  SupervisorConfig cfg;
  cfg.mode = SupervisorMode::kOff;
  WalkingController ctrl(gains::kGaits, gains::kGaitCount, cfg, 0);
  plant.reset(fixedPointQ(), fixedPointQd(), kLeftLeg);
  // Where each new stance toe is at its touchdown (the sum of step lengths would also count the
  // old stance toe's slip, which is not limited here).
  std::vector<double> landings;
  plant.onStep([&](const StepRecord&) { landings.push_back(plant.toePosition(plant.stance())[0]); });
  while (plant.stepsCompleted() < 12 && !plant.failure().failed && plant.time() < 12.0)
    plant.advanceHeld(ctrl.tick(plant.sense()).command, 1e-3);
  ASSERT_FALSE(landings.empty());
  for (std::size_t k = 0; k < landings.size(); ++k)
    EXPECT_TRUE(ode::groundUnder(o.disturbances, landings[k])) << "step " << k << " landed at x = " << landings[k];
  // The walk ends at the hole: every step lands before it, except that the falling robot's swing
  // toe may reach the far rim first (at 0.25 ms substeps it does, at 1.94 m, before the torso
  // passes its limit; at 0.1 ms the torso went first), which is ground, not a step into the hole.
  for (std::size_t k = 0; k + 1 < landings.size(); ++k) EXPECT_LT(landings[k], o.disturbances.hole_start_m);
  std::printf("hole [1.2, 1.8) m: %d steps, landings at", plant.stepsCompleted());
  for (double x : landings) std::printf(" %.3f", x);
  std::printf(" m, then '%s' at %.2f s\n", plant.failure().reason.c_str(), plant.failure().time_s);
  EXPECT_LT(plant.stepsCompleted(), 12);
  EXPECT_TRUE(plant.failure().failed);
}

}  // namespace
}  // namespace biped::sim
