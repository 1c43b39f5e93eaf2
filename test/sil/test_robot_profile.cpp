// Robot profiles: options, groups, the draws' ranges and their determinism per seed; and the
// firmware's finite-difference velocities (what today's firmware uses without velocities).
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_EQ(b.truth.mass_scale[0], 1.0);      // bodies off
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

// The harsh profile: realistic's groups plus the groups outside the firmware's model forms.
TEST(HarshProfile, EveryRealisticGroupPlusTheNewOnesAndRealisticUnchanged) {
  RobotProfileOptions harsh, realistic;
  std::string e;
  ASSERT_TRUE(parse({"--robot", "harsh", "--robot-seed", "5"}, harsh, e)) << e;
  ASSERT_TRUE(parse({"--robot", "realistic", "--robot-seed", "5"}, realistic, e)) << e;
  EXPECT_EQ(groupNames(harsh.groups),
            "actuators,bodies,encoders,imu,imu-offset,contacts,latency,ground,kinematics,payload-geometry,"
            "actuator-dynamics,imu-harsh,contacts-harsh,soft-ground");
  const RobotProfile h = drawRobotProfile(harsh), r = drawRobotProfile(realistic);
  // realistic's draws are the same with the harsh groups on (their own streams)...
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(h.truth.friction_scale[j], r.truth.friction_scale[j]);
    EXPECT_EQ(h.truth.torque_constant_scale[j], r.truth.torque_constant_scale[j]);
  }
  for (int b = 0; b < 7; ++b) EXPECT_EQ(h.truth.mass_scale[b], r.truth.mass_scale[b]);
  EXPECT_EQ(h.sensors.imu_offset_rad, r.sensors.imu_offset_rad);
  EXPECT_EQ(h.sensors.gyro_bias_max, r.sensors.gyro_bias_max);
  // ...and realistic has none of the harsh errors, nor their keys in its JSON.
  EXPECT_FALSE(r.sensors.harsh());
  EXPECT_EQ(r.truth.slope_rad, 0.0);
  EXPECT_EQ(r.truth.gear_stiffness_Nm_per_rad[0], 0.0);
  EXPECT_EQ(robotProfileJson(r).find("ground_slope_deg"), std::string::npos);
  EXPECT_NE(robotProfileJson(h).find("ground_slope_deg"), std::string::npos);
  EXPECT_TRUE(h.sensors.harsh());
}

TEST(HarshProfile, DrawsWithinTheirRangesDeterministicPerSeed) {
  for (std::uint64_t seed : {1u, 2u, 3u, 77u, 9101u}) {
    RobotProfileOptions o;
    std::string e;
    ASSERT_TRUE(parse({"--robot", "harsh"}, o, e)) << e;
    const RobotProfile p = drawRobotProfile(o, seed);
    EXPECT_EQ(robotProfileJson(p), robotProfileJson(drawRobotProfile(o, seed)));
    EXPECT_NE(robotProfileJson(p), robotProfileJson(drawRobotProfile(o, seed + 1)));
    const PlantTruthErrors& t = p.truth;
    const SensorSettings& s = p.sensors;
    const double deg = M_PI / 180;
    EXPECT_LE(std::abs(t.slope_rad), 2 * deg + 1e-15);
    EXPECT_EQ(t.step_every_m, 1.2);
    EXPECT_EQ(t.segment_height_m[0], 0.0);
    for (int i = 1; i < PlantTruthErrors::kMaxGroundSegments; ++i)
      EXPECT_NEAR(std::abs(t.segment_height_m[i] - t.segment_height_m[i - 1]), 0.01, 1e-12);
    for (int leg = 0; leg < 2; ++leg) {
      EXPECT_LE(std::abs(t.femur_length_delta_m[leg]), 0.001);
      EXPECT_LE(std::abs(t.tibia_length_delta_m[leg]), 0.001);
    }
    for (double v : s.encoder_offset_rad) EXPECT_LE(std::abs(v), 0.002);
    EXPECT_LE(std::abs(t.grasp_along_m), 0.03);
    EXPECT_LE(std::abs(t.grasp_across_m), 0.01);
    EXPECT_GE(t.payload_inertia_per_kg_m2, 2 * 0.05 * 0.05 / 12);
    EXPECT_LE(t.payload_inertia_per_kg_m2, 2 * 0.15 * 0.15 / 12);
    for (int j = 0; j < 6; ++j) {
      EXPECT_GE(t.breakaway_ratio[j], 1.2);
      EXPECT_LE(t.breakaway_ratio[j], 1.6);
      EXPECT_GE(t.stribeck_velocity_radps[j], 0.02);
      EXPECT_LE(t.stribeck_velocity_radps[j], 0.1);
      EXPECT_GE(t.backlash_rad[j], 0.1 * deg - 1e-15);
      EXPECT_LE(t.backlash_rad[j], 0.3 * deg + 1e-15);
      const bool arm = j >= 4;
      EXPECT_GE(t.gear_stiffness_Nm_per_rad[j], arm ? 2e3 : 1e4);
      EXPECT_LE(t.gear_stiffness_Nm_per_rad[j], arm ? 6e3 : 3e4);
      EXPECT_GT(t.gear_damping_Nms[j], 0.0);
      EXPECT_GE(t.no_load_speed_radps[j], 6.4);
      EXPECT_LE(t.no_load_speed_radps[j], 9.6);
    }
    // The IMU's true noise 1.5-2x the datasheet's (the firmware's filter keeps the datasheet's).
    const double f = s.gyro_noise_density / 1.7e-4;
    EXPECT_GE(f, 1.5);
    EXPECT_LE(f, 2.0);
    EXPECT_NEAR(s.accel_noise_density / 6e-4, f, 1e-12);
    EXPECT_NEAR(s.imu_pitch_noise / 3.5e-3, f, 1e-12);
    EXPECT_NEAR(s.gyro_bias_walk / 5e-5, f, 1e-12);
    EXPECT_GE(s.vibration_gyro_radps, 0.15);
    EXPECT_LE(s.vibration_gyro_radps, 0.3);
    EXPECT_GE(s.vibration_hz, 60.0);
    EXPECT_LE(s.vibration_hz, 150.0);
    for (double m : s.accel_axis_misalignment_rad) EXPECT_LE(std::abs(m), 0.01);
    EXPECT_LE(std::abs(s.gyro_drift_radps), 0.005);
    EXPECT_GE(s.contact_threshold_N, 20.0);
    EXPECT_LE(s.contact_threshold_N, 50.0);
    EXPECT_GE(s.contact_lag_s, 2e-3);
    EXPECT_LE(s.contact_lag_s, 5e-3);
    EXPECT_EQ(s.contact_miss_prob, 0.02);
    EXPECT_GE(t.soft_ground_stiffness_N_per_m, 2e5);
    EXPECT_LE(t.soft_ground_stiffness_N_per_m, 2e6);
  }
}

TEST(HarshProfile, GroupsAloneAndOff) {
  RobotProfileOptions harsh, alone, off;
  std::string e;
  ASSERT_TRUE(parse({"--robot", "harsh", "--robot-seed", "4"}, harsh, e)) << e;
  ASSERT_TRUE(parse({"--robot-groups", "kinematics,contacts-harsh", "--robot-seed", "4"}, alone, e)) << e;
  ASSERT_TRUE(parse({"--robot-groups", "none", "--robot-seed", "4"}, off, e)) << e;
  const RobotProfile h = drawRobotProfile(harsh), a = drawRobotProfile(alone), z = drawRobotProfile(off);
  for (int leg = 0; leg < 2; ++leg) EXPECT_EQ(a.truth.femur_length_delta_m[leg], h.truth.femur_length_delta_m[leg]);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(a.sensors.encoder_offset_rad[j], h.sensors.encoder_offset_rad[j]);
  EXPECT_EQ(a.sensors.contact_threshold_N, h.sensors.contact_threshold_N);
  EXPECT_EQ(a.truth.slope_rad, 0.0);  // ground off
  EXPECT_EQ(a.truth.breakaway_ratio[0], 0.0);
  EXPECT_EQ(a.sensors.vibration_gyro_radps, 0.0);
  // Everything off: zero errors, the ideal robot.
  EXPECT_FALSE(z.sensors.harsh());
  EXPECT_EQ(z.truth.grasp_along_m, 0.0);
  EXPECT_EQ(z.truth.step_every_m, 0.0);
  EXPECT_EQ(z.truth.soft_ground_stiffness_N_per_m, 0.0);
  EXPECT_EQ(robotProfileJson(z).find("ground_slope_deg"), std::string::npos);
}

TEST(HarshProfile, GroundOptionsWithAnyProfileAndLevelChecks) {
  RobotProfileOptions o;
  std::string e;
  ASSERT_TRUE(parse({"--ground-slope-deg", "-2.5"}, o, e)) << e;  // ideal robot on a slope
  RobotProfile p = drawRobotProfile(o);
  EXPECT_TRUE(p.ideal());
  EXPECT_DOUBLE_EQ(p.truth.slope_rad, -2.5 * M_PI / 180);
  EXPECT_EQ(p.truth.step_every_m, 0.0);
  ASSERT_TRUE(parse({"--robot", "realistic", "--ground-step-m", "0.02", "--ground-step-every-m", "2"}, o, e)) << e;
  p = drawRobotProfile(o);
  EXPECT_EQ(p.truth.slope_rad, 0.0);
  EXPECT_EQ(p.truth.step_every_m, 2.0);
  EXPECT_NEAR(std::abs(p.truth.segment_height_m[1]), 0.02, 1e-15);
  ASSERT_TRUE(parse({"--robot", "harsh", "--ground-slope-deg", "3"}, o, e)) << e;  // replaces the group's draw
  EXPECT_DOUBLE_EQ(drawRobotProfile(o).truth.slope_rad, 3 * M_PI / 180);
  ASSERT_TRUE(parse({"--robot", "harsh", "--rigid-gears"}, o, e)) << e;
  p = drawRobotProfile(o);
  EXPECT_EQ(p.truth.gear_stiffness_Nm_per_rad[0], 0.0);
  EXPECT_EQ(p.truth.backlash_rad[0], 0.0);
  EXPECT_GT(p.truth.breakaway_ratio[0], 0.0);
  EXPECT_FALSE(parse({"--backlash-max-deg", "0.2"}, o, e));  // its group is off
  EXPECT_NE(e.find("needs its group"), std::string::npos);
  EXPECT_FALSE(parse({"--ground-slope-max-deg", "3"}, o, e));
  EXPECT_FALSE(parse({"--ground-slope-deg", "30"}, o, e));
  EXPECT_FALSE(parse({"--robot", "harsh", "--contact-miss-prob", "1.5"}, o, e));
  EXPECT_FALSE(parse({"--robot", "harsh", "--imu-noise-factor-max", "1.2"}, o, e));
  EXPECT_FALSE(parse({"--robot-groups", "ground,wheels"}, o, e));
  EXPECT_NE(e.find("soft-ground"), std::string::npos);  // the list names the harsh groups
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
