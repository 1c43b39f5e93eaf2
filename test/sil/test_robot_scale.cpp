// --robot-scale (sil/robot_profile.h): a factor on every error of a group. 1 is today's robot bit
// for bit, 0 is the group left out (as --robot-groups without it), K the drawn errors times K; the
// factors that would make a robot no robot (negative masses, a probability above 1) are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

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

RobotProfileOptions parsed(std::vector<const char*> argv) {
  RobotProfileOptions o;
  std::string e;
  EXPECT_TRUE(parse(std::move(argv), o, e)) << e;
  return o;
}

// The truth's doubles as bits (0 and -0 differ, as they would in a walk's JSON).
std::vector<std::uint64_t> bits(const PlantTruthErrors& t) {
  static_assert(sizeof(PlantTruthErrors) % sizeof(std::uint64_t) == 0, "doubles only");
  std::vector<std::uint64_t> out(sizeof t / sizeof(std::uint64_t));
  std::memcpy(out.data(), &t, sizeof t);
  return out;
}

// Every draw, as bits: the truth (all doubles) and the sensors' JSON (%.17g round-trips), with the
// options' own header (profile, groups, scale) taken from `as` so that only the draws differ.
void expectSameDraws(RobotProfile a, const RobotProfile& b, const std::string& what) {
  EXPECT_EQ(bits(a.truth), bits(b.truth)) << what;
  a.options = b.options;
  EXPECT_EQ(robotProfileJson(a), robotProfileJson(b)) << what;
  EXPECT_EQ(a.sensors.encoder_bits, b.sensors.encoder_bits) << what;
  EXPECT_EQ(a.sensors.joint_velocity, b.sensors.joint_velocity) << what;
  EXPECT_EQ(a.sensors.imu_offset_rad, b.sensors.imu_offset_rad) << what;
  EXPECT_EQ(a.sensors.motor_encoders, b.sensors.motor_encoders) << what;
  EXPECT_EQ(a.sensors.motor_encoder_bits, b.sensors.motor_encoder_bits) << what;
  EXPECT_EQ(a.sensor_seed, b.sensor_seed) << what;
}

const char* const kRealisticGroups[] = {"actuators", "bodies", "encoders", "imu", "imu-offset", "contacts", "latency"};
const char* const kHarshGroups[] = {"ground",    "kinematics",     "payload-geometry", "actuator-dynamics",
                                    "imu-harsh", "contacts-harsh", "soft-ground"};

TEST(RobotScale, OneIsTodaysRobotBitForBit) {
  for (const char* profile : {"realistic", "harsh"})
    for (std::uint64_t seed : {1u, 5u, 10007u, 19998u}) {
      const RobotProfile today = drawRobotProfile(parsed({"--robot", profile}), seed);
      const RobotProfile all = drawRobotProfile(parsed({"--robot", profile, "--robot-scale", "1"}), seed);
      EXPECT_FALSE(all.options.scaled());
      EXPECT_EQ(robotProfileJson(all), robotProfileJson(today)) << profile;  // no "scale" key either
      expectSameDraws(all, today, std::string(profile) + " --robot-scale 1");
      std::vector<std::string> specs(std::begin(kRealisticGroups), std::end(kRealisticGroups));
      if (std::string(profile) == "harsh") specs.insert(specs.end(), std::begin(kHarshGroups), std::end(kHarshGroups));
      for (std::string& g : specs) {
        g += "=1";
        expectSameDraws(drawRobotProfile(parsed({"--robot", profile, "--robot-scale", g.c_str()}), seed), today, g);
      }
    }
}

TEST(RobotScale, ZeroIsTheGroupLeftOut) {
  // Each group at 0 draws what the profile without that group draws (every other group untouched).
  const std::string realistic = "actuators,bodies,encoders,imu,imu-offset,contacts,latency";
  const std::string harsh =
      realistic + ",ground,kinematics,payload-geometry,actuator-dynamics,imu-harsh,contacts-harsh,soft-ground";
  for (const char* profile : {"realistic", "harsh"}) {
    const std::string all = std::string(profile) == "harsh" ? harsh : realistic;
    std::vector<std::string> groups;
    for (std::size_t a = 0, b; a < all.size(); a = b + 1) {
      b = all.find(',', a);
      if (b == std::string::npos) b = all.size();
      groups.push_back(all.substr(a, b - a));
    }
    for (const std::string& g : groups) {
      if (g == "imu-offset") continue;  // the offset is imu's too: below
      std::string rest;
      for (const std::string& h : groups)
        if (h != g) rest += (rest.empty() ? "" : ",") + h;
      const std::string spec = g + "=0";
      for (std::uint64_t seed : {3u, 12345u}) {
        const RobotProfile zero = drawRobotProfile(parsed({"--robot", profile, "--robot-scale", spec.c_str()}), seed);
        const RobotProfile without = drawRobotProfile(parsed({"--robot-groups", rest.c_str()}), seed);
        expectSameDraws(zero, without, std::string(profile) + " " + spec);
      }
    }
  }
  // imu-offset=0: the offset gone, the rest of imu as drawn (as --imu-offset 0).
  const RobotProfile zero = drawRobotProfile(parsed({"--robot", "realistic", "--robot-scale", "imu-offset=0"}), 8);
  const RobotProfile set = drawRobotProfile(parsed({"--robot", "realistic", "--imu-offset", "0"}), 8);
  EXPECT_EQ(zero.sensors.imu_offset_rad, 0.0);
  EXPECT_FALSE(std::signbit(zero.sensors.imu_offset_rad));
  expectSameDraws(zero, set, "imu-offset=0");
  // Every group at 0: the ideal robot's draws.
  for (const char* profile : {"realistic", "harsh"})
    expectSameDraws(drawRobotProfile(parsed({"--robot", profile, "--robot-scale", "0"}), 4),
                    drawRobotProfile(parsed({"--robot", "ideal"}), 4), std::string(profile) + " --robot-scale 0");
}

TEST(RobotScale, KTimesEachDrawnError) {
  const std::uint64_t seed = 10203;
  const RobotProfile one = drawRobotProfile(parsed({"--robot", "harsh"}), seed);
  auto at = [&](const char* spec) {
    return drawRobotProfile(parsed({"--robot", "harsh", "--robot-scale", spec}), seed);
  };
  const RobotProfile a = at("actuators=2"), b = at("bodies=4"), s = at("imu=3"), o = at("imu-offset=5");
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(a.truth.friction_scale[j] - 1, 2 * (one.truth.friction_scale[j] - 1), 1e-12);
    EXPECT_NEAR(a.truth.torque_constant_scale[j] - 1, 2 * (one.truth.torque_constant_scale[j] - 1), 1e-12);
  }
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(b.truth.mass_scale[k] - 1, 4 * (one.truth.mass_scale[k] - 1), 1e-12);
    EXPECT_NEAR(b.truth.com_scale[k] - 1, 4 * (one.truth.com_scale[k] - 1), 1e-12);
  }
  EXPECT_EQ(b.truth.friction_scale[0], one.truth.friction_scale[0]);  // another group: untouched
  EXPECT_NEAR(s.sensors.gyro_noise_density, 3 * one.sensors.gyro_noise_density, 1e-15);
  EXPECT_NEAR(s.sensors.accel_bias_max, 3 * one.sensors.accel_bias_max, 1e-15);
  EXPECT_EQ(s.sensors.imu_offset_rad, one.sensors.imu_offset_rad);  // imu-offset's, which is on
  EXPECT_NEAR(o.sensors.imu_offset_rad, 5 * one.sensors.imu_offset_rad, 1e-15);
  // encoders: the count's size x K (4: two bits fewer, on the motors' encoders too).
  const RobotProfile e = at("encoders=4"), half = at("encoders=0.5");
  EXPECT_EQ(e.sensors.encoder_bits, 15);
  EXPECT_EQ(e.sensors.motor_encoder_bits, 12);
  EXPECT_EQ(half.sensors.encoder_bits, 18);
  EXPECT_FALSE(e.sensors.joint_velocity);
  // The harsh groups.
  const RobotProfile g = at("ground=2"), k = at("kinematics=3"), p = at("payload-geometry=2");
  EXPECT_NEAR(g.truth.slope_rad, 2 * one.truth.slope_rad, 1e-15);
  EXPECT_NEAR(g.truth.segment_height_m[5], 2 * one.truth.segment_height_m[5], 1e-15);
  EXPECT_NEAR(k.truth.femur_length_delta_m[1], 3 * one.truth.femur_length_delta_m[1], 1e-15);
  EXPECT_NEAR(k.sensors.encoder_offset_rad[2], 3 * one.sensors.encoder_offset_rad[2], 1e-15);
  EXPECT_NEAR(p.truth.grasp_along_m, 2 * one.truth.grasp_along_m, 1e-15);
  EXPECT_NEAR(p.truth.payload_inertia_per_kg_m2, 2 * one.truth.payload_inertia_per_kg_m2, 1e-15);
  const RobotProfile d = at("actuator-dynamics=2");
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(d.truth.breakaway_ratio[j] - 1, 2 * (one.truth.breakaway_ratio[j] - 1), 1e-12);
    EXPECT_NEAR(d.truth.backlash_rad[j], 2 * one.truth.backlash_rad[j], 1e-15);
    EXPECT_NEAR(d.truth.gear_stiffness_Nm_per_rad[j], one.truth.gear_stiffness_Nm_per_rad[j] / 2, 1e-9);
    EXPECT_NEAR(d.truth.gear_damping_Nms[j], one.truth.gear_damping_Nms[j] / std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(d.truth.no_load_speed_radps[j], one.truth.no_load_speed_radps[j] / 2, 1e-12);
    EXPECT_EQ(d.truth.stribeck_velocity_radps[j], one.truth.stribeck_velocity_radps[j]);  // a shape, not a size
  }
  const RobotProfile ih = at("imu-harsh=2"), c = at("contacts-harsh=3"), sg = at("soft-ground=4");
  const double f = one.sensors.gyro_noise_density / 1.7e-4;
  EXPECT_NEAR(ih.sensors.gyro_noise_density / 1.7e-4 - 1, 2 * (f - 1), 1e-9);
  EXPECT_NEAR(ih.sensors.vibration_accel_mps2, 2 * one.sensors.vibration_accel_mps2, 1e-12);
  EXPECT_NEAR(ih.sensors.gyro_drift_radps, 2 * one.sensors.gyro_drift_radps, 1e-15);
  EXPECT_EQ(ih.sensors.vibration_hz, one.sensors.vibration_hz);
  EXPECT_NEAR(c.sensors.contact_threshold_N, 3 * one.sensors.contact_threshold_N, 1e-12);
  EXPECT_NEAR(c.sensors.contact_lag_s, 3 * one.sensors.contact_lag_s, 1e-15);
  EXPECT_NEAR(c.sensors.contact_miss_prob, 0.06, 1e-15);
  EXPECT_NEAR(sg.truth.soft_ground_stiffness_N_per_m, one.truth.soft_ground_stiffness_N_per_m / 4, 1e-6);
  // One factor for every group; the JSON says which.
  const RobotProfile all = at("2");
  EXPECT_NEAR(all.truth.backlash_rad[0], 2 * one.truth.backlash_rad[0], 1e-15);
  EXPECT_EQ(all.sensors.latency_ticks, 1);  // one tick or none
  EXPECT_NE(robotProfileJson(all).find("\"scale\": {\"actuators\": 2, \"bodies\": 2"), std::string::npos);
  EXPECT_NE(robotProfileJson(a).find("\"scale\": {\"actuators\": 2}"), std::string::npos);
  // The same factor and seed, the same robot.
  EXPECT_EQ(robotProfileJson(at("actuators=2")), robotProfileJson(a));
}

TEST(RobotScale, RefusesWhatIsNoRobot) {
  RobotProfileOptions o;
  std::string e;
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "ground=2"}, o, e));  // group off
  EXPECT_NE(e.find("not on"), std::string::npos);
  EXPECT_FALSE(parse({"--robot-scale", "2"}, o, e));  // ideal: nothing to scale
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "latency=0.5"}, o, e));
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "actuators=4"}, o, e));  // friction 1 - 1.2 < 0
  EXPECT_NE(e.find("below 1"), std::string::npos);
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "bodies=34"}, o, e));      // masses 1 - 1.02
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "encoders=1024"}, o, e));  // 7 bits
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "imu-offset=30"}, o, e));  // 0.6 rad
  EXPECT_FALSE(parse({"--robot", "harsh", "--robot-scale", "contacts-harsh=60"}, o, e));  // p = 1.2
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "-1"}, o, e));
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "imu=x"}, o, e));
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "wheels=2"}, o, e));
  EXPECT_FALSE(parse({"--robot", "realistic", "--robot-scale", "imu,bodies=2"}, o, e));
  ASSERT_TRUE(parse({"--robot", "realistic", "--robot-scale", "actuators=3,bodies=0.5,latency=0"}, o, e)) << e;
  EXPECT_EQ(o.scaleOf(kGroupActuators), 3.0);
  EXPECT_EQ(o.scaleOf(kGroupBodies), 0.5);
  EXPECT_EQ(o.scaleOf(kGroupImu), 1.0);
  EXPECT_EQ(drawRobotProfile(o).sensors.latency_ticks, 0);
}

}  // namespace
}  // namespace biped::sim
