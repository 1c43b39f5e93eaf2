// The robot file: written and read back exactly, refused for another model or outside physical
// bounds, and a nominal identity changes nothing in the walking controller's tick.
#include <gtest/gtest.h>

#include <cmath>

#include "commander/robot_file.h"
#include "gait_library.h"
#include "walking/walking_controller.h"

namespace biped {
namespace {

RobotFileContents nominalContents() {
  RobotFileContents c;
  c.name = "test robot";
  c.procedure = "none";
  c.identity.pinned[0] = c.identity.pinned[1] = pinnedMassDistribution();
  c.identity.imu_offset_known = true;
  c.identity.imu_offset_rad = 0.0123;
  c.identity.imu_offset_sigma_rad = 0.0004;
  for (auto& s : c.sigma) {
    s.K.setConstant(0.001);
    s.first_moment.setConstant(0.002);
    s.link_inertia.setZero();
    s.mass_kg = 0.0;
  }
  c.samples = 1234;
  return c;
}

TEST(RobotFile, RoundTripsExactly) {
  const RobotFileContents c = nominalContents();
  const std::string text = formatRobotFile(c);
  RobotFileContents back;
  std::string error;
  ASSERT_TRUE(parseRobotFile(text, back, error)) << error;
  EXPECT_EQ(back.name, c.name);
  EXPECT_EQ(back.identity.imu_offset_rad, c.identity.imu_offset_rad);
  EXPECT_TRUE(back.identity.imu_offset_known);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(back.identity.pinned[s].K, c.identity.pinned[s].K);
    EXPECT_EQ(back.identity.pinned[s].first_moment, c.identity.pinned[s].first_moment);
  }
  EXPECT_EQ(back.identity.file_hash, fnv1a(text));
  EXPECT_EQ(formatRobotFile(back), text);  // byte for byte
}

TEST(RobotFile, RefusesAnotherModelsHash) {
  std::string text = formatRobotFile(nominalContents());
  const std::string key = "model_hash = \"";
  const auto at = text.find(key) + key.size();
  text[at] = text[at] == '0' ? '1' : '0';
  RobotFileContents back;
  std::string error;
  EXPECT_FALSE(parseRobotFile(text, back, error));
  EXPECT_NE(error.find("not this firmware's model"), std::string::npos) << error;
}

TEST(RobotFile, RefusesValuesOutsidePhysicalBounds) {
  std::string error;
  RobotFileContents c = nominalContents();
  c.identity.pinned[1].first_moment[kTorso] *= 2.0;  // twice the torso's first moment: another robot
  EXPECT_FALSE(parseRobotFile(formatRobotFile(c), c, error));
  EXPECT_NE(error.find("first_moment"), std::string::npos) << error;
  c = nominalContents();
  c.identity.pinned[0].K(kForearm, kForearm) = -10.0;  // not positive definite
  EXPECT_FALSE(checkPhysicalBounds(c, error));
  c = nominalContents();
  c.identity.imu_offset_rad = 0.5;
  EXPECT_FALSE(checkPhysicalBounds(c, error));
  c = nominalContents();
  c.torque_constant_scale[2] = 3.0;
  EXPECT_FALSE(checkPhysicalBounds(c, error));
}

// The estimate's gain and the mean over windows (two calibration loads, the harsh robot): written
// only when set, read back exactly; a file without them (one calibration load) reads the defaults.
TEST(RobotFile, GainAndAverageWindowsAreOptionalKeys) {
  RobotFileContents c = nominalContents();
  const std::string plain = formatRobotFile(c);
  EXPECT_EQ(plain.find("payload_gain"), std::string::npos);
  EXPECT_EQ(plain.find("average_windows"), std::string::npos);
  RobotFileContents back;
  std::string error;
  ASSERT_TRUE(parseRobotFile(plain, back, error)) << error;
  EXPECT_EQ(back.identity.payload_gain, 1.0);
  EXPECT_EQ(back.identity.estimate_average_windows, 1);
  c.identity.payload_bias_kg = 0.15;  // within 0.2 kg since the harsh robot
  c.identity.payload_gain = 1.2258537092221984;
  c.identity.payload_gain_sigma = 0.0328;
  c.identity.estimate_average_windows = 8;
  const std::string text = formatRobotFile(c);
  ASSERT_TRUE(parseRobotFile(text, back, error)) << error;
  EXPECT_EQ(back.identity.payload_gain, c.identity.payload_gain);
  EXPECT_EQ(back.identity.payload_gain_sigma, c.identity.payload_gain_sigma);
  EXPECT_EQ(back.identity.estimate_average_windows, 8);
  EXPECT_EQ(formatRobotFile(back), text);
  SupervisorConfig sup;
  applyRobotIdentity(back.identity, sup);
  EXPECT_EQ(sup.estimate_gain, c.identity.payload_gain);
  EXPECT_EQ(sup.estimate_average_windows, 8);
  // Out of bounds.
  for (double gain : {0.5, 1.5, std::nan("")}) {
    c.identity.payload_gain = gain;
    EXPECT_FALSE(checkPhysicalBounds(c, error)) << gain;
  }
  c.identity.payload_gain = 1.1;
  c.identity.payload_bias_kg = 0.25;
  EXPECT_FALSE(checkPhysicalBounds(c, error));
  c.identity.payload_bias_kg = 0.0;
  for (int n : {0, 17}) {
    c.identity.estimate_average_windows = n;
    EXPECT_FALSE(checkPhysicalBounds(c, error)) << n;
  }
  std::string half = plain;
  half.replace(half.find("payload_bias_sigma_kg"), 0, "average_windows = 2.5\n");
  EXPECT_FALSE(parseRobotFile(half, back, error));
  EXPECT_NE(error.find("average_windows"), std::string::npos) << error;
}

TEST(RobotFile, RefusesMalformedText) {
  RobotFileContents back;
  std::string error;
  const std::string good = formatRobotFile(nominalContents());
  EXPECT_FALSE(parseRobotFile("", back, error));
  EXPECT_FALSE(parseRobotFile(good + "extra_key = 1\n", back, error));
  EXPECT_NE(error.find("unknown key"), std::string::npos) << error;
  std::string truncated = good.substr(0, good.size() / 2);
  EXPECT_FALSE(parseRobotFile(truncated, back, error));
  std::string bad_number = good;
  bad_number.replace(bad_number.find("samples = 1234"), 14, "samples = 12x4");
  EXPECT_FALSE(parseRobotFile(bad_number, back, error));
  EXPECT_FALSE(loadRobotFile("/nonexistent/robot.toml", back, error));
}

// The nominal table as a robot file gives the same commands as no robot file, bit for bit.
TEST(RobotFile, NominalIdentityChangesNothing) {
  RobotFileContents c = nominalContents();
  c.identity.imu_offset_known = false;
  SupervisorConfig sup;
  sup.mode = SupervisorMode::kBracket;
  WalkingController plain(gains::kGaits, gains::kGaitCount, sup, 0);
  WalkingController with(gains::kGaits, gains::kGaitCount, sup, 0);
  with.setRobot(&c.identity);
  SensedState s{};
  const GaitParameters& g = gains::kGaits[0];
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    s.joint_position[j] = 0.1 * (j + 1);
    s.joint_velocity[j] = 0.2;
  }
  s.has_joint_velocity = true;
  s.torso_pitch = g.fixed_point[kTorsoPitch];
  s.foot_contact[kLeftLeg] = true;
  for (int k = 0; k < 50; ++k) {
    s.time_s = 1e-3 * (k + 1);
    const auto a = plain.tick(s), b = with.tick(s);
    for (int j = 0; j < kNumPhysicalJoints; ++j) ASSERT_EQ(a.command.torque[j], b.command.torque[j]);
  }
}

}  // namespace
}  // namespace biped
