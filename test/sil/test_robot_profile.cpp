// Robot profiles: options, groups, the draws' ranges and their determinism per seed; and the
// firmware's finite-difference velocities (what today's firmware uses without velocities).
#include <gtest/gtest.h>

#include "estimation/finite_difference_velocity.h"
#include "robot_profile.h"

namespace biped::sim {
namespace {

bool parse(std::vector<const char*> argv, RobotProfileOptions& o, std::string& error) {
  argv.insert(argv.begin(), "prog");
  cli::Args args(robotProfileOptionSpecs());
  if (!args.parse(static_cast<int>(argv.size()), argv.data())) {
    error = args.error();
    return false;
  }
  return parseRobotProfileOptions(args, o, error);
}

TEST(RobotProfile, IdealByDefaultRealisticHasEveryGroup) {
  RobotProfileOptions o;
  std::string e;
  ASSERT_TRUE(parse({}, o, e)) << e;
  const RobotProfile ideal = drawRobotProfile(o);
  EXPECT_TRUE(ideal.ideal());
  EXPECT_TRUE(ideal.sensors.joint_velocity);
  EXPECT_EQ(ideal.sensors.encoder_bits, 0);
  EXPECT_EQ(ideal.truth.friction_scale[0], 1.0);
  ASSERT_TRUE(parse({"--robot", "realistic", "--robot-seed", "5"}, o, e)) << e;
  EXPECT_EQ(groupNames(o.groups), "actuators,bodies,encoders,imu,imu-offset,contacts,latency");
  const RobotProfile r = drawRobotProfile(o);
  EXPECT_EQ(r.sensors.encoder_bits, 17);
  EXPECT_FALSE(r.sensors.joint_velocity);
  EXPECT_EQ(r.sensors.gyro_noise_density, 1.7e-4);
  EXPECT_EQ(r.sensors.gyro_bias_max, 0.005);
  EXPECT_EQ(r.sensors.gyro_bias_walk, 5e-5);
  EXPECT_EQ(r.sensors.accel_noise_density, 6e-4);
  EXPECT_EQ(r.sensors.accel_bias_max, 0.05);
  EXPECT_EQ(r.sensors.imu_pitch_noise, 3.5e-3);
  EXPECT_LE(std::abs(r.sensors.imu_offset_rad), 0.02);
  EXPECT_EQ(r.sensors.contact_bounce_s, 2e-3);
  EXPECT_EQ(r.sensors.latency_ticks, 1);
  for (int j = 0; j < 6; ++j) {
    EXPECT_GE(r.truth.friction_scale[j], 0.7);
    EXPECT_LE(r.truth.friction_scale[j], 1.3);
    EXPECT_GE(r.truth.torque_constant_scale[j], 0.95);
    EXPECT_LE(r.truth.torque_constant_scale[j], 1.05);
  }
  for (int b = 0; b < 7; ++b)
    for (double v : {r.truth.mass_scale[b], r.truth.inertia_scale[b], r.truth.com_scale[b]}) {
      EXPECT_GE(v, 0.97);
      EXPECT_LE(v, 1.03);
    }
}

TEST(RobotProfile, GroupsAloneDrawWhatTheyDrawInRealistic) {
  RobotProfileOptions all, alone;
  std::string e;
  ASSERT_TRUE(parse({"--robot", "realistic", "--robot-seed", "9"}, all, e)) << e;
  ASSERT_TRUE(parse({"--robot-groups", "actuators,imu-offset", "--robot-seed", "9"}, alone, e)) << e;
  EXPECT_EQ(alone.profile, "custom");
  const RobotProfile a = drawRobotProfile(all), b = drawRobotProfile(alone);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(a.truth.friction_scale[j], b.truth.friction_scale[j]);
  EXPECT_EQ(a.sensors.imu_offset_rad, b.sensors.imu_offset_rad);
  EXPECT_EQ(b.truth.mass_scale[0], 1.0);  // bodies off
  EXPECT_EQ(b.sensors.imu_pitch_noise, 0.0);  // the rest of imu off
  EXPECT_TRUE(b.sensors.joint_velocity);
  // Same seed, same draws; another seed, others.
  EXPECT_EQ(robotProfileJson(drawRobotProfile(all)), robotProfileJson(a));
  EXPECT_NE(robotProfileJson(drawRobotProfile(all, 10)), robotProfileJson(a));
}

TEST(RobotProfile, LevelsAndTheirChecks) {
  RobotProfileOptions o;
  std::string e;
  ASSERT_TRUE(parse({"--robot-groups", "imu-offset", "--imu-offset", "0.05"}, o, e)) << e;
  EXPECT_EQ(drawRobotProfile(o).sensors.imu_offset_rad, 0.05);
  ASSERT_TRUE(parse({"--robot-groups", "imu", "--imu-offset-max", "0.05", "--robot-seed", "3"}, o, e)) << e;
  EXPECT_LE(std::abs(drawRobotProfile(o).sensors.imu_offset_rad), 0.05);
  ASSERT_TRUE(parse({"--robot-groups", "encoders", "--encoder-bits", "14"}, o, e)) << e;
  EXPECT_EQ(drawRobotProfile(o).sensors.encoder_bits, 14);
  EXPECT_FALSE(parse({"--imu-offset", "0.05"}, o, e));  // its group is off
  EXPECT_NE(e.find("needs its group"), std::string::npos);
  EXPECT_FALSE(parse({"--robot", "perfect"}, o, e));
  EXPECT_FALSE(parse({"--robot-groups", "imu,wheels"}, o, e));
  EXPECT_FALSE(parse({"--robot", "realistic", "--sensor-latency-ticks", "2"}, o, e));
  EXPECT_FALSE(parse({"--robot", "realistic", "--friction-error", "1.5"}, o, e));
  EXPECT_FALSE(parse({"--robot-seed", "-1"}, o, e));
  ASSERT_TRUE(parse({"--robot", "realistic", "--robot-groups", "none"}, o, e)) << e;
  EXPECT_EQ(o.groups, 0u);
}

TEST(FiniteDifferenceVelocity, DifferencesOverTheMeasuredTick) {
  FiniteDifferenceVelocity fd;
  double p[kNumPhysicalJoints] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, v[kNumPhysicalJoints];
  fd.differentiate(p, 1000, v);
  for (double x : v) EXPECT_EQ(x, 0.0);  // no previous sample
  fd.commit(p, 1000);
  double q[kNumPhysicalJoints];
  for (int j = 0; j < kNumPhysicalJoints; ++j) q[j] = p[j] + 0.001 * (j + 1);
  fd.differentiate(q, 3000, v);  // a lost state: 2 ms, measured
  for (int j = 0; j < kNumPhysicalJoints; ++j) EXPECT_NEAR(v[j], 0.5 * (j + 1), 1e-9);
  fd.differentiate(q, 1000, v);  // time did not advance
  for (double x : v) EXPECT_EQ(x, 0.0);
  fd.differentiate(q, 2000, v);  // not committed: the reference is still the first sample
  EXPECT_NEAR(v[0], 1.0, 1e-9);
}

}  // namespace
}  // namespace biped::sim
