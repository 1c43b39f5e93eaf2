// Commissioning against the plant's truth: the procedure sees only the firmware's estimate and
// commands; this test alone reads the plant's true bodies and IMU offset and holds what
// commissioning found against them. Robot seeds 424242-424244 are used by no sweep or document.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "commissioning/commissioning.h"
#include "gait_library.h"
#include "ode/true_mass_distribution.h"
#include "tools/walk_estimate_error.h"

namespace biped {
namespace {

sim::RobotProfile robotWith(unsigned groups, std::uint64_t seed) {
  sim::RobotProfileOptions o;
  o.profile = groups == sim::kAllGroups ? "realistic" : "custom";
  o.groups = groups;
  o.seed = seed;
  return sim::drawRobotProfile(o);
}

commission::CommissionSettings settingsFor(const sim::RobotProfile& robot) {
  commission::CommissionSettings s;
  s.walk.plant = "ode";
  s.walk.robot = robot;
  s.walk.supervisor.mode = SupervisorMode::kBracket;
  return s;
}

// The base parameters of one stance: off-diagonal K, K_jj + I_j, first moments.
std::vector<double> base(const MassDistribution& d) {
  std::vector<double> b;
  for (int j = 0; j < kNumLinks; ++j)
    for (int k = j + 1; k < kNumLinks; ++k) b.push_back(d.K(j, k));
  for (int l = 0; l < kNumLinks; ++l) b.push_back(d.K(l, l) + d.link_inertia[l]);
  for (int l = 0; l < kNumLinks; ++l) b.push_back(d.first_moment[l]);
  return b;
}

// Mean p_hat - p from step 6 of a walk carrying `kg` with the supervisor.
double walkBias(const commission::CommissionSettings& s, const RobotIdentity* robot, double kg) {
  walk::WalkOptions o = s.walk;
  o.payload = plant::PayloadSchedule(kg);
  o.steps = 40;
  o.robot_identity = robot;
  const walk::WalkResult r = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  EXPECT_FALSE(r.fell);
  return test::meanEstimateError(r, kg);
}

// A realistic robot: commissioning within its budget, the IMU offset against the truth, and the
// payload estimate unbiased at two loads other than the calibration's.
TEST(Commission, RealisticRobotIsCommissioned) {
  const sim::RobotProfile robot = robotWith(sim::kAllGroups, 424242);
  const commission::CommissionSettings s = settingsFor(robot);
  commission::CommissionResult r;
  std::string error;
  ASSERT_TRUE(commission::commissionRobot(s, r, error)) << error;
  const RobotFileContents& c = r.fit.contents;
  EXPECT_LE(r.walked_s, 120.0) << "commissioning walks at most 2 minutes";
  EXPECT_TRUE(checkPhysicalBounds(c, error)) << error;
  std::printf("IMU offset: truth %+.5f identified %+.5f (sigma %.5f, error %+.5f rad)\n", robot.sensors.imu_offset_rad,
              c.identity.imu_offset_rad, c.identity.imu_offset_sigma_rad,
              c.identity.imu_offset_rad - robot.sensors.imu_offset_rad);
  EXPECT_TRUE(c.identity.imu_offset_known);
  EXPECT_NEAR(c.identity.imu_offset_rad, robot.sensors.imu_offset_rad, 1e-3);
  const double before_low = walkBias(s, nullptr, 0.07), before_high = walkBias(s, nullptr, 0.33);
  const double after_low = walkBias(s, &c.identity, 0.07), after_high = walkBias(s, &c.identity, 0.33);
  std::printf("payload estimate bias: calibration %+.1f g; at 70 g %+.1f -> %+.1f g, at 330 g %+.1f -> %+.1f g\n",
              1e3 * c.identity.payload_bias_kg, 1e3 * before_low, 1e3 * after_low, 1e3 * before_high, 1e3 * after_high);
  EXPECT_LT(std::abs(after_low), 0.005);
  EXPECT_LT(std::abs(after_high), 0.005);
}

// Where its assumptions hold (the firmware's state exact, the bodies wrong), the inertial fit over
// every equation finds the bodies: most of the robot's own error is gone from the base parameters.
TEST(Commission, InertialFitFindsTheBodiesWithExactSensors) {
  const sim::RobotProfile robot = robotWith(sim::kGroupBodies, 424243);
  commission::CommissionSettings s = settingsFor(robot);
  s.fit.rows = 0x7f;
  s.identified_model = true;
  commission::CommissionResult r;
  std::string error;
  ASSERT_TRUE(commission::commissionRobot(s, r, error)) << error;
  const MassDistribution& nominal = pinnedMassDistribution();
  for (int st = 0; st < 2; ++st) {
    const auto truth = base(sim::trueMassDistribution(robot.truth, st == 0 ? kLeftLeg : kRightLeg));
    const auto found = base(r.fit.contents.identity.pinned[st]), nom = base(nominal);
    double before = 0.0, after = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const double scale = std::abs(nom[i]) + 0.01;
      before += std::pow((truth[i] - nom[i]) / scale, 2);
      after += std::pow((found[i] - truth[i]) / scale, 2);
    }
    std::printf("stance %d: base-parameter error (relative norm) %.4f nominal, %.4f identified\n", st,
                std::sqrt(before), std::sqrt(after));
    EXPECT_LT(std::sqrt(after), 0.3 * std::sqrt(before));
  }
}

// A robot file holding the nominal robot (no IMU offset known, no bias) changes nothing in a
// realistic walk with the firmware estimating its state: every step's figures bit for bit.
TEST(Commission, NominalRobotFileChangesNoRealisticWalk) {
  commission::CommissionSettings s = settingsFor(robotWith(sim::kAllGroups, 424245));
  RobotIdentity nominal;
  nominal.pinned[0] = nominal.pinned[1] = pinnedMassDistribution();
  walk::WalkOptions o = s.walk;
  o.payload = plant::PayloadSchedule(0.17);
  o.steps = 12;
  const walk::WalkResult plain = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  o.robot_identity = &nominal;
  const walk::WalkResult with = walk::runWalk(gains::kGaits, gains::kGaitCount, o);
  ASSERT_EQ(plain.steps.size(), with.steps.size());
  ASSERT_GE(plain.steps.size(), 12u);
  for (std::size_t k = 0; k < plain.steps.size(); ++k) {
    EXPECT_EQ(plain.steps[k].energy_J, with.steps[k].energy_J) << k;
    EXPECT_EQ(plain.steps[k].duration_s, with.steps[k].duration_s) << k;
    EXPECT_EQ(plain.steps[k].p_hat_kg, with.steps[k].p_hat_kg) << k;
    EXPECT_EQ(plain.steps[k].controller_index, with.steps[k].controller_index) << k;
  }
}

TEST(Commission, SameSeedSameFileByteForByte) {
  commission::CommissionSettings s = settingsFor(robotWith(sim::kAllGroups, 424244));
  s.steps = 30;  // shorter walks: determinism does not need the full procedure
  commission::CommissionResult a, b;
  std::string error;
  ASSERT_TRUE(commission::commissionRobot(s, a, error)) << error;
  ASSERT_TRUE(commission::commissionRobot(s, b, error)) << error;
  EXPECT_EQ(formatRobotFile(a.fit.contents), formatRobotFile(b.fit.contents));
}

}  // namespace
}  // namespace biped
