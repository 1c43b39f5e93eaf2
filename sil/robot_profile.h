// Robot profiles: which of the plant-only errors of the robot "as it is" are on, at which
// levels, all drawn from one seed. `--robot ideal` (default) is the firmware's own model with
// exact sensors; `--robot realistic` switches on every group; `--robot-groups` picks groups
// alone; level options change one number each. Used by sil-plant, walk, campaign and tools/sil
// (sil/ode/README.md, "Robot profiles", has every number and its source).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/cli_args.h"
#include "ode/ode_plant_options.h"
#include "sensors/sensor_settings.h"

namespace biped::sim {

enum RobotGroup : unsigned {
  kGroupActuators = 1u << 0,  // true friction and torque constants
  kGroupBodies = 1u << 1,     // link masses, inertias, COM offsets
  kGroupEncoders = 1u << 2,   // quantized angles, no joint velocities on the bus
  kGroupImu = 1u << 3,        // gyro, accelerometer, IMU pitch noise and mounting offset
  kGroupImuOffset = 1u << 4,  // the IMU mounting offset alone (part of imu)
  kGroupContacts = 1u << 5,   // bouncing contact switches
  kGroupLatency = 1u << 6,    // one tick from sampling to publication
};
inline constexpr unsigned kAllGroups = kGroupActuators | kGroupBodies | kGroupEncoders | kGroupImu | kGroupImuOffset |
                                       kGroupContacts | kGroupLatency;

// Levels, defaulting to the numbers for this class of robot and IMU.
struct RobotLevels {
  double friction_error = 0.3;          // true friction = nominal x U[1 - e, 1 + e], per joint
  double torque_constant_error = 0.05;  // torque constant x U[1 - e, 1 + e], per joint
  double body_error = 0.03;             // mass, inertia, COM distance x U[1 - e, 1 + e], per body
  int encoder_bits = 17;
  double gyro_noise_density = 1.7e-4;   // rad/s/sqrt(Hz)
  double gyro_bias_max = 0.005;         // rad/s
  double gyro_bias_walk = 5e-5;         // rad/s/sqrt(s)
  double accel_noise_density = 6e-4;    // m/s^2/sqrt(Hz)
  double accel_bias_max = 0.05;         // m/s^2
  double imu_pitch_noise = 3.5e-3;      // rad RMS
  double imu_offset_max = 0.02;         // rad (0.05: the stress level)
  bool imu_offset_fixed = false;        // --imu-offset RAD
  double imu_offset_rad = 0.0;
  double contact_bounce_ms = 2.0;
  int latency_ticks = 1;
};

struct RobotProfileOptions {
  std::string profile = "ideal";  // ideal, realistic, or custom (--robot-groups given)
  unsigned groups = 0;
  std::uint64_t seed = 1;
  RobotLevels levels;
};

struct RobotProfile {
  RobotProfileOptions options;
  PlantTruthErrors truth;  // the plant's true parameters: OdePlantOptions::truth_errors
  SensorSettings sensors;  // the IMU offset already drawn (imu_offset_fixed)
  std::uint64_t sensor_seed = 1;
  bool ideal() const { return options.groups == 0; }
};

// The command-line options of a profile (appended to each tool's own).
std::vector<cli::OptionSpec> robotProfileOptionSpecs();
// Reads them; false with a message on bad input (unknown group, a level without its group...).
bool parseRobotProfileOptions(cli::Args& args, RobotProfileOptions& out, std::string& error);
// Everything drawn from options.seed (or `seed` when given: campaigns vary it per run).
RobotProfile drawRobotProfile(const RobotProfileOptions& options);
RobotProfile drawRobotProfile(const RobotProfileOptions& options, std::uint64_t seed);

std::string groupNames(unsigned groups);  // "actuators,bodies,..." or "none"
// The profile as a JSON object (profile, groups, seed, levels in use, the draws).
std::string robotProfileJson(const RobotProfile& p);

}  // namespace biped::sim
