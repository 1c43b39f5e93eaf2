// Robot profiles: which of the plant-only errors of the robot "as it is" are on, at which
// levels, all drawn from one seed. `--robot ideal` (default) is the firmware's own model with
// exact sensors; `--robot realistic` switches on every group of errors in the forms the firmware's
// model has; `--robot harsh` adds the groups outside those forms (kHarshGroups); `--robot-groups`
// picks groups alone; level options change one number each. `--ground-slope-deg` and
// `--ground-step-m` set the ground with any profile. Used by sil-plant, walk, campaign and tools/sil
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
                                       kGroupContacts | kGroupLatency;  // realistic
// The harsh profile's groups beyond realistic's: errors outside the firmware's model forms.
enum HarshGroup : unsigned {
  kGroupGround = 1u << 7,           // a slope and height steps
  kGroupKinematics = 1u << 8,       // femur and tibia lengths, encoder zero offsets
  kGroupPayloadGeometry = 1u << 9,  // the grasp off the hand point, the payload's own inertia
  kGroupActuatorDynamics =
      1u << 10,                    // Stribeck friction with stiction, backlash and gear compliance, torque-speed line
  kGroupImuHarsh = 1u << 11,       // noise above the datasheet, touchdown vibration, axis misalignment, bias drift
  kGroupContactsHarsh = 1u << 12,  // force threshold, lag and missed touchdowns of the switches
  kGroupSoftGround = 1u << 13,     // a compliant ground contact
};
inline constexpr unsigned kHarshGroups = kGroupGround | kGroupKinematics | kGroupPayloadGeometry |
                                         kGroupActuatorDynamics | kGroupImuHarsh | kGroupContactsHarsh |
                                         kGroupSoftGround;
inline constexpr int kGroupCount = 14;  // bits 0 ... 13 above

// Levels, defaulting to the numbers for this class of robot and IMU.
struct RobotLevels {
  double friction_error = 0.3;          // true friction = nominal x U[1 - e, 1 + e], per joint
  double torque_constant_error = 0.05;  // torque constant x U[1 - e, 1 + e], per joint
  double body_error = 0.03;             // mass, inertia, COM distance x U[1 - e, 1 + e], per body
  int encoder_bits = 17;
  double gyro_noise_density = 1.7e-4;  // rad/s/sqrt(Hz)
  double gyro_bias_max = 0.005;        // rad/s
  double gyro_bias_walk = 5e-5;        // rad/s/sqrt(s)
  double accel_noise_density = 6e-4;   // m/s^2/sqrt(Hz)
  double accel_bias_max = 0.05;        // m/s^2
  double imu_pitch_noise = 3.5e-3;     // rad RMS
  double imu_offset_max = 0.02;        // rad (0.05: the stress level)
  bool imu_offset_fixed = false;       // --imu-offset RAD
  double imu_offset_rad = 0.0;
  double contact_bounce_ms = 2.0;
  int latency_ticks = 1;
  // harsh (sil/ode/README.md has each number's reason). ground: the slope drawn within +-max, or
  // set (--ground-slope-deg, with any profile); height steps of +-step every step_every.
  double ground_slope_max_deg = 2.0;
  bool ground_slope_fixed = false;
  double ground_slope_deg = 0.0;
  double ground_step_m = 0.01;  // the ground group's; --ground-step-m sets it with any profile
  bool ground_step_given = false;
  double ground_step_every_m = 1.2;
  // kinematics
  double link_length_error_m = 0.001;  // femur and tibia lengths + U[-e, e], per leg
  double encoder_offset_max_rad = 0.002;
  // payload-geometry
  double grasp_along_max_m = 0.03;
  double grasp_across_max_m = 0.01;
  double payload_box_max_m = 0.15;  // sides U[0.05, max]
  // actuator-dynamics
  double breakaway_ratio_max = 1.6;  // U[1.2, max]
  double backlash_max_deg = 0.3;     // U[max / 3, max]
  bool gear_compliance = true;
  double gear_stiffness_scale = 1.0;  // x the drawn stiffness
  double gear_damping_scale = 1.0;    // x the drawn damping ratio
  double no_load_speed_radps = 8.0;   // x U[0.8, 1.2] per joint
  bool motor_encoders = true;         // on each rotor (--no-motor-encoders: none, the stream before them)
  int motor_encoder_bits = 14;        // a count per motor turn, with the encoders group (else exact)
  // imu-harsh
  double imu_noise_factor_max = 2.0;  // the imu group's noise and bias walk x U[1.5, max]
  double imu_vibration_gyro_radps = 0.3;
  double imu_vibration_accel_mps2 = 8.0;
  double imu_misalignment_max_rad = 0.01;
  double imu_drift_gyro_radps = 0.005;
  double imu_drift_accel_mps2 = 0.1;
  // contacts-harsh
  double contact_threshold_max_N = 50.0;  // U[0.4 max, max]
  double contact_lag_max_ms = 5.0;        // U[0.4 max, max]
  double contact_miss_prob = 0.02;
  // soft-ground
  double soft_ground_stiffness_min_N_per_m = 2e5;  // log-uniform in [min, 10 min]
};

struct RobotProfileOptions {
  std::string profile = "ideal";  // ideal, realistic, harsh, or custom (--robot-groups given)
  unsigned groups = 0;
  std::uint64_t seed = 1;
  RobotLevels levels;
  // --robot-scale: each group's errors times its factor, by the group's bit index (sil/ode/README.md,
  // "Scaling an error"): 1 draws exactly what the group draws (bit for bit), 0 leaves the group out
  // of the draw (as --robot-groups without it), K the drawn errors' sizes times K.
  double scale[kGroupCount] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  double scaleOf(unsigned group_bit) const;  // 1 for a bit that is no group
  bool scaled() const;                       // any factor but 1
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
// The levels a draw uses: options.levels with every scaled group's levels times its factor
// (--robot-scale; the levels themselves when nothing is scaled).
RobotLevels scaledLevels(const RobotProfileOptions& o);
// Is the ground anything but the plane z = 0 (the ground group, --ground-slope-deg, --ground-step-m)?
bool groundShaped(const RobotProfileOptions& o);
// The profile as a JSON object (profile, groups, seed, levels in use, the draws).
std::string robotProfileJson(const RobotProfile& p);

}  // namespace biped::sim
