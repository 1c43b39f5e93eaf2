#include "robot_profile.h"

#include <cmath>
#include <random>
#include <sstream>

#include "common/json_writer.h"
#include "sensors/robot_sensors.h"

namespace biped::sim {
namespace {

struct GroupName {
  const char* name;
  unsigned bit;
};
constexpr GroupName kGroups[] = {{"actuators", kGroupActuators},
                                 {"bodies", kGroupBodies},
                                 {"encoders", kGroupEncoders},
                                 {"imu", kGroupImu},
                                 {"imu-offset", kGroupImuOffset},
                                 {"contacts", kGroupContacts},
                                 {"latency", kGroupLatency},
                                 {"ground", kGroupGround},
                                 {"kinematics", kGroupKinematics},
                                 {"payload-geometry", kGroupPayloadGeometry},
                                 {"actuator-dynamics", kGroupActuatorDynamics},
                                 {"imu-harsh", kGroupImuHarsh},
                                 {"contacts-harsh", kGroupContactsHarsh},
                                 {"soft-ground", kGroupSoftGround}};
constexpr const char* kGroupList =
    "actuators, bodies, encoders, imu, imu-offset, contacts, latency, ground, kinematics, payload-geometry, "
    "actuator-dynamics, imu-harsh, contacts-harsh, soft-ground, or none";

// Streams of the truth draws (the sensors use 0-5 of the sensor seed, robot_sensors.cpp).
enum TruthStream : std::uint64_t {
  kFrictionStream = 100,
  kTorqueConstantStream,
  kMassStream,
  kInertiaStream,
  kComStream
};
// The harsh groups' streams: new ones, so realistic's draws stay exactly what they were.
enum HarshStream : std::uint64_t {
  kLinkLengthStream = 200,
  kEncoderOffsetStream,
  kPayloadGeometryStream,
  kActuatorDynamicsStream,
  kImuHarshStream,
  kContactsHarshStream,
  kGroundSlopeStream,
  kGroundStepStream,
  kSoftGroundStream,
};

constexpr double kDeg = M_PI / 180.0;
constexpr double kRobotMass_kg = 35.5;  // the table's seven bodies, for the soft ground's damping

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

void drawScales(double* out, int n, double error, std::uint64_t seed, std::uint64_t stream) {
  std::mt19937_64 rng(streamSeed(seed, stream));
  std::uniform_real_distribution<double> u(1.0 - error, 1.0 + error);
  for (int i = 0; i < n; ++i) out[i] = u(rng);  // drawn even at error 0 (all 1): same stream use
}

bool parseGroups(const std::string& text, unsigned& groups, std::string& error) {
  groups = 0;
  if (text == "none") return true;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    bool found = false;
    for (const GroupName& g : kGroups)
      if (item == g.name) {
        groups |= g.bit;
        found = true;
      }
    if (!found) {
      error = "unknown robot group '" + item + "' (" + kGroupList + ")";
      return false;
    }
  }
  return true;
}

int groupIndex(unsigned bit) {
  for (int i = 0; i < kGroupCount; ++i)
    if (bit == (1u << i)) return i;
  return -1;
}

const char* groupName(unsigned bit) {
  for (const GroupName& g : kGroups)
    if (g.bit == bit) return g.name;
  return "?";
}

// The groups whose factor is 0: left out of the draw.
unsigned zeroScaled(const RobotProfileOptions& o) {
  unsigned out = 0;
  for (int i = 0; i < kGroupCount; ++i)
    if ((o.groups & (1u << i)) && o.scale[i] == 0.0) out |= 1u << i;
  return out;
}

// A draw of 1 + error, its error times k (exactly the draw at k = 1).
double scaledRatio(double drawn, double k) { return k == 1.0 ? drawn : 1.0 + k * (drawn - 1.0); }

// --robot-scale K (every group of the profile) or GROUP=K,... (those groups, each on).
bool parseScale(const std::string& text, RobotProfileOptions& o, std::string& error) {
  auto factor = [&](const std::string& item, double& k) {
    if (!cli::Args::parseNumber(item, k) || k < 0 || k > 1000)
      return (error = "--robot-scale: '" + item + "' is not a factor in [0, 1000]"), false;
    return true;
  };
  if (text.find('=') == std::string::npos) {
    double k = 1;
    if (!factor(text, k)) return false;
    if (o.groups == 0) return (error = "--robot-scale needs a profile with error groups (--robot realistic)"), false;
    for (int i = 0; i < kGroupCount; ++i)
      if (o.groups & (1u << i)) o.scale[i] = (1u << i) == kGroupLatency && k != 0 ? 1.0 : k;
    return true;
  }
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t eq = item.find('=');
    unsigned bit = 0;
    if (eq == std::string::npos || !parseGroups(item.substr(0, eq), bit, error) || bit == 0 || (bit & (bit - 1)))
      return (error = "--robot-scale: '" + item + "' is not GROUP=K (" + kGroupList + ")"), false;
    double k = 1;
    if (!factor(item.substr(eq + 1), k)) return false;
    if ((o.groups & bit) == 0)
      return (error = std::string("--robot-scale: group ") + groupName(bit) + " is not on"), false;
    if (bit == kGroupLatency && k != 0 && k != 1)
      return (error = "--robot-scale: latency is one tick or none: 0 or 1"), false;
    o.scale[groupIndex(bit)] = k;
  }
  return true;
}

// The levels after --robot-scale must still describe a robot.
bool checkScaledLevels(const RobotProfileOptions& o, std::string& error) {
  const RobotLevels l = scaledLevels(o);
  const char* why = nullptr;
  if (l.friction_error >= 1 || l.torque_constant_error >= 1 || l.body_error >= 1)
    why = "friction, torque constant and body errors must stay below 1 (nothing negative)";
  else if (l.encoder_bits < 8 || l.encoder_bits > 30 || l.motor_encoder_bits < 8 || l.motor_encoder_bits > 30)
    why = "encoder bits must stay in [8, 30] (encoders: a factor 2 is one bit fewer)";
  else if (l.imu_offset_max > 0.5 || std::abs(l.imu_offset_rad) > 0.5)
    why = "IMU offsets must stay within 0.5 rad";
  else if (l.contact_bounce_ms > 50 || l.contact_lag_max_ms > 50)
    why = "the switches' bounce and lag must stay within 50 ms";
  else if (l.ground_slope_max_deg > 15 || std::abs(l.ground_slope_deg) > 15 || l.ground_step_m > 0.1)
    why = "ground slopes must stay within 15 degrees and steps within 0.1 m";
  else if (l.contact_miss_prob > 1)
    why = "the missed-touchdown probability must stay within 1";
  else if (l.link_length_error_m > 0.05 || l.encoder_offset_max_rad > 0.5 || l.imu_misalignment_max_rad > 0.5 ||
           l.backlash_max_deg > 5)
    why = "link lengths must stay within 0.05 m, offsets and misalignments within 0.5 rad, backlash within 5 degrees";
  if (why) error = std::string("--robot-scale: ") + why;
  return why == nullptr;
}

void drawHarsh(const RobotProfileOptions& o, const RobotProfileOptions& scales, std::uint64_t seed, RobotProfile& p);

}  // namespace

double RobotProfileOptions::scaleOf(unsigned group_bit) const {
  const int i = groupIndex(group_bit);
  return i < 0 ? 1.0 : scale[i];
}

bool RobotProfileOptions::scaled() const {
  for (double k : scale)
    if (k != 1.0) return true;
  return false;
}

RobotLevels scaledLevels(const RobotProfileOptions& o) {
  RobotLevels l = o.levels;
  // A factor of 0 leaves its group out of the draw instead (but the IMU offset is imu's too).
  auto k = [&](unsigned bit) {
    const double f = o.scaleOf(bit);
    return (o.groups & bit) && f != 0.0 ? f : 1.0;
  };
  const double actuators = k(kGroupActuators), bodies = k(kGroupBodies), encoders = k(kGroupEncoders);
  l.friction_error *= actuators;
  l.torque_constant_error *= actuators;
  l.body_error *= bodies;
  if (encoders != 1.0) {  // the count's size times the factor: 2 is one bit fewer (rounded to whole bits)
    const int fewer = static_cast<int>(std::lround(std::log2(encoders)));
    l.encoder_bits -= fewer;
    l.motor_encoder_bits -= fewer;
  }
  const double imu = k(kGroupImu);
  l.gyro_noise_density *= imu;
  l.gyro_bias_max *= imu;
  l.gyro_bias_walk *= imu;
  l.accel_noise_density *= imu;
  l.accel_bias_max *= imu;
  l.imu_pitch_noise *= imu;
  // The mounting offset is imu-offset's when that group is on, else imu's.
  const bool offset_group = o.groups & kGroupImuOffset;
  const double offset = offset_group ? o.scaleOf(kGroupImuOffset) : imu;
  l.imu_offset_max *= offset;
  l.imu_offset_rad *= offset;
  if (offset == 0.0) l.imu_offset_rad = 0.0;  // not -0
  l.contact_bounce_ms *= k(kGroupContacts);
  const double ground = k(kGroupGround);
  l.ground_slope_max_deg *= ground;
  if (o.groups & kGroupGround) {  // the set slope and steps are the ground group's when it is on
    l.ground_slope_deg *= ground;
    l.ground_step_m *= ground;
  }
  const double kinematics = k(kGroupKinematics);
  l.link_length_error_m *= kinematics;
  l.encoder_offset_max_rad *= kinematics;
  const double payload = k(kGroupPayloadGeometry);
  l.grasp_along_max_m *= payload;
  l.grasp_across_max_m *= payload;
  // actuator-dynamics: backlash x K, the gears' compliance x K (stiffness / K, the damping ratio
  // kept), the torque lost per rad/s x K (no-load speed / K); the stiction above Coulomb in the draw.
  const double dynamics = k(kGroupActuatorDynamics);
  l.backlash_max_deg *= dynamics;
  if (dynamics != 1.0) {
    l.gear_stiffness_scale /= dynamics;
    l.no_load_speed_radps /= dynamics;
  }
  const double imu_harsh = k(kGroupImuHarsh);
  l.imu_vibration_gyro_radps *= imu_harsh;
  l.imu_vibration_accel_mps2 *= imu_harsh;
  l.imu_misalignment_max_rad *= imu_harsh;
  l.imu_drift_gyro_radps *= imu_harsh;
  l.imu_drift_accel_mps2 *= imu_harsh;
  const double contacts_harsh = k(kGroupContactsHarsh);
  l.contact_threshold_max_N *= contacts_harsh;
  l.contact_lag_max_ms *= contacts_harsh;
  l.contact_miss_prob *= contacts_harsh;
  if (k(kGroupSoftGround) != 1.0) l.soft_ground_stiffness_min_N_per_m /= k(kGroupSoftGround);  // compliance x K
  return l;
}

std::vector<cli::OptionSpec> robotProfileOptionSpecs() {
  return {
      {"robot", true,
       "robot profile: ideal (default: exact sensors, plant = model), realistic (every group in the model's forms) "
       "or harsh (realistic's and the groups outside those forms)",
       "NAME"},
      {"robot-groups", true,
       "instead of the profile's: actuators,bodies,encoders,imu,imu-offset,contacts,latency,ground,kinematics,"
       "payload-geometry,actuator-dynamics,imu-harsh,contacts-harsh,soft-ground or none",
       "LIST"},
      {"robot-seed", true, "seed of every draw of the profile (default 1)", "N"},
      {"robot-scale", true,
       "every error of the profile's groups x K, or GROUP=K,... those groups' (0: the group left out, 1: as drawn; "
       "sil/ode/README.md: \"Scaling an error\")",
       "K|SPEC"},
      {"friction-error", true, "actuators: true friction = nominal x U[1-e, 1+e] (default 0.3)", "E"},
      {"torque-constant-error", true, "actuators: torque constant x U[1-e, 1+e] (default 0.05)", "E"},
      {"body-error", true, "bodies: mass, inertia, COM distance x U[1-e, 1+e] (default 0.03)", "E"},
      {"encoder-bits", true, "encoders: absolute encoder resolution, 2 pi / 2^bits (default 17)", "N"},
      {"gyro-noise", true, "imu: gyro white noise, rad/s/sqrt(Hz) (default 1.7e-4)", "D"},
      {"gyro-bias", true, "imu: gyro turn-on bias within +-this, rad/s (default 0.005)", "RAD/S"},
      {"gyro-bias-walk", true, "imu: gyro bias random walk, rad/s/sqrt(s) (default 5e-5)", "W"},
      {"accel-noise", true, "imu: accelerometer white noise, m/s^2/sqrt(Hz) (default 6e-4)", "D"},
      {"accel-bias", true, "imu: accelerometer bias within +-this, m/s^2 (default 0.05)", "M/S2"},
      {"imu-pitch-noise", true, "imu: noise of the IMU's pitch output, rad RMS (default 3.5e-3)", "RAD"},
      {"imu-offset-max", true, "imu, imu-offset: mounting offset drawn within +-this, rad (default 0.02; 0.05 stress)",
       "RAD"},
      {"imu-offset", true, "imu, imu-offset: this mounting offset exactly, rad (e.g. 0.05)", "RAD"},
      {"contact-bounce-ms", true, "contacts: switch bounce after touchdown and lift-off, ms (default 2)", "MS"},
      {"sensor-latency-ticks", true, "latency: ticks from sampling to publication, 0 or 1 (default 1)", "N"},
      {"ground-slope-deg", true,
       "the ground's slope, degrees (+: uphill; any profile; default: flat, or the ground group's draw)", "DEG"},
      {"ground-step-m", true, "height steps of +-this every --ground-step-every-m (any profile; ground group: 0.01)",
       "M"},
      {"ground-slope-max-deg", true, "ground: slope drawn within +-this, degrees (default 2)", "DEG"},
      {"ground-step-every-m", true, "ground, --ground-step-m: distance between height steps, m (default 1.2)", "M"},
      {"link-length-error-m", true, "kinematics: femur and tibia lengths + U[-e, e], m (default 0.001)", "M"},
      {"encoder-offset-max", true, "kinematics: encoder zero offsets within +-this, rad (default 0.002)", "RAD"},
      {"grasp-along-max-m", true,
       "payload-geometry: grasp off the hand point along the forearm within +-this (default 0.03)", "M"},
      {"grasp-across-max-m", true, "payload-geometry: and across it (default 0.01)", "M"},
      {"payload-box-max-m", true, "payload-geometry: the payload a box of sides U[0.05, this] (default 0.15)", "M"},
      {"breakaway-ratio-max", true, "actuator-dynamics: stiction = U[1.2, this] x Coulomb (default 1.6)", "R"},
      {"backlash-max-deg", true, "actuator-dynamics: backlash U[this/3, this], degrees (default 0.3)", "DEG"},
      {"gear-stiffness-scale", true,
       "actuator-dynamics: gear stiffness x this (default 1: legs U[1e4, 3e4], arm U[2e3, 6e3] N m/rad)", "F"},
      {"gear-damping-scale", true, "actuator-dynamics: gear damping ratio x this (default 1: U[0.05, 0.1])", "F"},
      {"rigid-gears", false, "actuator-dynamics: no gear compliance (and so no backlash, no motor encoders)", ""},
      {"no-load-speed", true, "actuator-dynamics: no-load joint speed x U[0.8, 1.2], rad/s (default 8)", "RAD/S"},
      {"no-motor-encoders", false, "actuator-dynamics: no motor-side encoders on the bus", ""},
      {"motor-encoder-bits", true,
       "actuator-dynamics: motor-side encoder bits a motor turn (default 14; exact without the encoders group)", "N"},
      {"imu-noise-factor-max", true, "imu-harsh: IMU noise and bias walk x U[1.5, this] of the datasheet's (default 2)",
       "F"},
      {"imu-vibration-gyro", true, "imu-harsh: touchdown vibration on the gyro, U[a/2, a] rad/s (default 0.3)",
       "RAD/S"},
      {"imu-vibration-accel", true, "imu-harsh: touchdown vibration on the accelerometer, U[a/2, a] m/s^2 (default 8)",
       "M/S2"},
      {"imu-misalignment-max", true, "imu-harsh: accelerometer axes turned within +-this, rad (default 0.01)", "RAD"},
      {"imu-drift-gyro", true, "imu-harsh: gyro warm-up drift within +-this, rad/s (default 0.005)", "RAD/S"},
      {"imu-drift-accel", true, "imu-harsh: accelerometer warm-up drift within +-this, m/s^2 (default 0.1)", "M/S2"},
      {"contact-threshold-max-n", true, "contacts-harsh: switch threshold U[0.4 t, t], N (default 50)", "N"},
      {"contact-lag-max-ms", true, "contacts-harsh: switch lag U[0.4 l, l], ms (default 5)", "MS"},
      {"contact-miss-prob", true, "contacts-harsh: probability a touchdown is missed (default 0.02)", "P"},
      {"soft-ground-stiffness", true, "soft-ground: contact stiffness log-uniform in [k, 10 k], N/m (default 2e5)",
       "N/M"}};
}

bool parseRobotProfileOptions(cli::Args& args, RobotProfileOptions& o, std::string& error) {
  o = RobotProfileOptions{};
  o.profile = args.string("robot", "ideal");
  if (o.profile == "ideal")
    o.groups = 0;
  else if (o.profile == "realistic")
    o.groups = kAllGroups;
  else if (o.profile == "harsh")
    o.groups = kAllGroups | kHarshGroups;
  else
    return (error = "--robot must be ideal, realistic or harsh (got '" + o.profile + "')"), false;
  if (args.has("robot-groups")) {
    if (!parseGroups(args.string("robot-groups"), o.groups, error)) return false;
    o.profile = "custom";  // the groups replace the profile's: say so in every report
  }
  double seed = 1;
  RobotLevels& l = o.levels;
  double bits = l.encoder_bits, latency = l.latency_ticks, motor_bits = l.motor_encoder_bits;
  if (!args.number("robot-seed", 1, seed) || !args.number("friction-error", l.friction_error, l.friction_error) ||
      !args.number("torque-constant-error", l.torque_constant_error, l.torque_constant_error) ||
      !args.number("body-error", l.body_error, l.body_error) || !args.number("encoder-bits", bits, bits) ||
      !args.number("gyro-noise", l.gyro_noise_density, l.gyro_noise_density) ||
      !args.number("gyro-bias", l.gyro_bias_max, l.gyro_bias_max) ||
      !args.number("gyro-bias-walk", l.gyro_bias_walk, l.gyro_bias_walk) ||
      !args.number("accel-noise", l.accel_noise_density, l.accel_noise_density) ||
      !args.number("accel-bias", l.accel_bias_max, l.accel_bias_max) ||
      !args.number("imu-pitch-noise", l.imu_pitch_noise, l.imu_pitch_noise) ||
      !args.number("imu-offset-max", l.imu_offset_max, l.imu_offset_max) ||
      !args.number("imu-offset", 0.0, l.imu_offset_rad) ||
      !args.number("contact-bounce-ms", l.contact_bounce_ms, l.contact_bounce_ms) ||
      !args.number("sensor-latency-ticks", latency, latency) ||
      !args.number("ground-slope-deg", 0.0, l.ground_slope_deg) ||
      !args.number("ground-slope-max-deg", l.ground_slope_max_deg, l.ground_slope_max_deg) ||
      !args.number("ground-step-m", l.ground_step_m, l.ground_step_m) ||
      !args.number("ground-step-every-m", l.ground_step_every_m, l.ground_step_every_m) ||
      !args.number("link-length-error-m", l.link_length_error_m, l.link_length_error_m) ||
      !args.number("encoder-offset-max", l.encoder_offset_max_rad, l.encoder_offset_max_rad) ||
      !args.number("grasp-along-max-m", l.grasp_along_max_m, l.grasp_along_max_m) ||
      !args.number("grasp-across-max-m", l.grasp_across_max_m, l.grasp_across_max_m) ||
      !args.number("payload-box-max-m", l.payload_box_max_m, l.payload_box_max_m) ||
      !args.number("breakaway-ratio-max", l.breakaway_ratio_max, l.breakaway_ratio_max) ||
      !args.number("backlash-max-deg", l.backlash_max_deg, l.backlash_max_deg) ||
      !args.number("no-load-speed", l.no_load_speed_radps, l.no_load_speed_radps) ||
      !args.number("motor-encoder-bits", motor_bits, motor_bits) ||
      !args.number("gear-stiffness-scale", l.gear_stiffness_scale, l.gear_stiffness_scale) ||
      !args.number("gear-damping-scale", l.gear_damping_scale, l.gear_damping_scale) ||
      !args.number("imu-noise-factor-max", l.imu_noise_factor_max, l.imu_noise_factor_max) ||
      !args.number("imu-vibration-gyro", l.imu_vibration_gyro_radps, l.imu_vibration_gyro_radps) ||
      !args.number("imu-vibration-accel", l.imu_vibration_accel_mps2, l.imu_vibration_accel_mps2) ||
      !args.number("imu-misalignment-max", l.imu_misalignment_max_rad, l.imu_misalignment_max_rad) ||
      !args.number("imu-drift-gyro", l.imu_drift_gyro_radps, l.imu_drift_gyro_radps) ||
      !args.number("imu-drift-accel", l.imu_drift_accel_mps2, l.imu_drift_accel_mps2) ||
      !args.number("contact-threshold-max-n", l.contact_threshold_max_N, l.contact_threshold_max_N) ||
      !args.number("contact-lag-max-ms", l.contact_lag_max_ms, l.contact_lag_max_ms) ||
      !args.number("contact-miss-prob", l.contact_miss_prob, l.contact_miss_prob) ||
      !args.number("soft-ground-stiffness", l.soft_ground_stiffness_min_N_per_m, l.soft_ground_stiffness_min_N_per_m))
    return (error = args.error()), false;
  l.ground_slope_fixed = args.has("ground-slope-deg");
  l.ground_step_given = args.has("ground-step-m");
  l.gear_compliance = !args.has("rigid-gears");
  l.motor_encoders = !args.has("no-motor-encoders");
  if (motor_bits != static_cast<int>(motor_bits) || motor_bits < 8 || motor_bits > 30)
    return (error = "--motor-encoder-bits must be an integer in [8, 30]"), false;
  l.motor_encoder_bits = static_cast<int>(motor_bits);
  if (std::abs(l.ground_slope_deg) > 15 || l.ground_slope_max_deg < 0 || l.ground_slope_max_deg > 15)
    return (error = "ground slopes must be within 15 degrees"), false;
  if (l.ground_step_m < 0 || l.ground_step_m > 0.1 || !(l.ground_step_every_m >= 0.1))
    return (error = "--ground-step-m must be in [0, 0.1] and --ground-step-every-m at least 0.1"), false;
  for (double v : {l.link_length_error_m, l.encoder_offset_max_rad, l.grasp_along_max_m, l.grasp_across_max_m,
                   l.backlash_max_deg, l.no_load_speed_radps, l.imu_vibration_gyro_radps, l.imu_vibration_accel_mps2,
                   l.imu_misalignment_max_rad, l.imu_drift_gyro_radps, l.imu_drift_accel_mps2,
                   l.contact_threshold_max_N, l.contact_lag_max_ms, l.soft_ground_stiffness_min_N_per_m})
    if (v < 0) return (error = "harsh levels must be >= 0"), false;
  if (!(l.gear_stiffness_scale > 0) || l.gear_stiffness_scale > 1e3 || l.gear_damping_scale < 0 ||
      l.gear_damping_scale > 100)
    return (error = "--gear-stiffness-scale must be in (0, 1000], --gear-damping-scale in [0, 100]"), false;
  if (l.link_length_error_m > 0.05 || l.grasp_along_max_m > 0.15 || l.grasp_across_max_m > 0.1 ||
      l.payload_box_max_m < 0.05 || l.payload_box_max_m > 0.5 || l.breakaway_ratio_max < 1.2 ||
      l.breakaway_ratio_max > 5 || l.backlash_max_deg > 5 || l.imu_noise_factor_max < 1.5 ||
      l.imu_noise_factor_max > 10 || l.contact_lag_max_ms > 50 || l.contact_miss_prob < 0 || l.contact_miss_prob > 1 ||
      l.encoder_offset_max_rad > 0.5 || l.imu_misalignment_max_rad > 0.5)
    return (error = "a harsh level is out of its range (see --help and sil/ode/README.md)"), false;
  if (seed < 0 || seed != static_cast<double>(static_cast<std::int64_t>(seed)) || seed > 9e15)
    return (error = "--robot-seed must be a non-negative integer"), false;
  o.seed = static_cast<std::uint64_t>(seed);
  l.imu_offset_fixed = args.has("imu-offset");
  if (bits != static_cast<int>(bits) || bits < 8 || bits > 30)
    return (error = "--encoder-bits must be an integer in [8, 30]"), false;
  if (latency != 0 && latency != 1) return (error = "--sensor-latency-ticks must be 0 or 1"), false;
  l.encoder_bits = static_cast<int>(bits);
  l.latency_ticks = static_cast<int>(latency);
  for (double e : {l.friction_error, l.torque_constant_error, l.body_error})
    if (e < 0 || e >= 1)
      return (error = "--friction-error, --torque-constant-error and --body-error must be in [0, 1)"), false;
  for (double v : {l.gyro_noise_density, l.gyro_bias_max, l.gyro_bias_walk, l.accel_noise_density, l.accel_bias_max,
                   l.imu_pitch_noise, l.imu_offset_max, l.contact_bounce_ms})
    if (v < 0) return (error = "sensor levels must be >= 0"), false;
  if (std::abs(l.imu_offset_rad) > 0.5 || l.imu_offset_max > 0.5)
    return (error = "IMU offsets must be within 0.5 rad"), false;
  if (l.contact_bounce_ms > 50) return (error = "--contact-bounce-ms must be within [0, 50]"), false;
  // A level for a group that is off would silently do nothing: refuse it.
  struct Needs {
    const char* option;
    unsigned groups;
  };
  const Needs needs[] = {{"friction-error", kGroupActuators},
                         {"torque-constant-error", kGroupActuators},
                         {"body-error", kGroupBodies},
                         {"encoder-bits", kGroupEncoders},
                         {"gyro-noise", kGroupImu},
                         {"gyro-bias", kGroupImu},
                         {"gyro-bias-walk", kGroupImu},
                         {"accel-noise", kGroupImu},
                         {"accel-bias", kGroupImu},
                         {"imu-pitch-noise", kGroupImu},
                         {"imu-offset-max", kGroupImu | kGroupImuOffset},
                         {"imu-offset", kGroupImu | kGroupImuOffset},
                         {"contact-bounce-ms", kGroupContacts},
                         {"sensor-latency-ticks", kGroupLatency},
                         {"ground-slope-max-deg", kGroupGround},
                         {"ground-step-every-m", kGroupGround},  // or with --ground-step-m (below)
                         {"link-length-error-m", kGroupKinematics},
                         {"encoder-offset-max", kGroupKinematics},
                         {"grasp-along-max-m", kGroupPayloadGeometry},
                         {"grasp-across-max-m", kGroupPayloadGeometry},
                         {"payload-box-max-m", kGroupPayloadGeometry},
                         {"breakaway-ratio-max", kGroupActuatorDynamics},
                         {"backlash-max-deg", kGroupActuatorDynamics},
                         {"rigid-gears", kGroupActuatorDynamics},
                         {"gear-stiffness-scale", kGroupActuatorDynamics},
                         {"gear-damping-scale", kGroupActuatorDynamics},
                         {"no-load-speed", kGroupActuatorDynamics},
                         {"no-motor-encoders", kGroupActuatorDynamics},
                         {"motor-encoder-bits", kGroupActuatorDynamics},
                         {"imu-noise-factor-max", kGroupImuHarsh},
                         {"imu-vibration-gyro", kGroupImuHarsh},
                         {"imu-vibration-accel", kGroupImuHarsh},
                         {"imu-misalignment-max", kGroupImuHarsh},
                         {"imu-drift-gyro", kGroupImuHarsh},
                         {"imu-drift-accel", kGroupImuHarsh},
                         {"contact-threshold-max-n", kGroupContactsHarsh},
                         {"contact-lag-max-ms", kGroupContactsHarsh},
                         {"contact-miss-prob", kGroupContactsHarsh},
                         {"soft-ground-stiffness", kGroupSoftGround}};
  for (const Needs& n : needs)
    if (args.has(n.option) && (o.groups & n.groups) == 0 &&
        !(std::string(n.option) == "ground-step-every-m" && l.ground_step_given))
      return (error = std::string("--") + n.option + " needs its group on (--robot realistic or --robot-groups)"),
             false;
  return !args.has("robot-scale") || (parseScale(args.string("robot-scale"), o, error) && checkScaledLevels(o, error));
}

RobotProfile drawRobotProfile(const RobotProfileOptions& o) { return drawRobotProfile(o, o.seed); }

RobotProfile drawRobotProfile(const RobotProfileOptions& options, std::uint64_t seed) {
  const RobotProfileOptions& given = options;
  RobotProfile p;
  p.options = given;
  p.options.seed = seed;
  p.sensor_seed = seed;
  // What is drawn: the groups whose factor is not 0, at their scaled levels (the options
  // themselves when nothing is scaled).
  RobotProfileOptions o = given;
  o.groups &= ~zeroScaled(given);
  o.levels = scaledLevels(given);
  const RobotLevels& l = o.levels;
  if (o.groups & kGroupActuators) {
    drawScales(p.truth.friction_scale, kNumPhysicalJoints, l.friction_error, seed, kFrictionStream);
    drawScales(p.truth.torque_constant_scale, kNumPhysicalJoints, l.torque_constant_error, seed, kTorqueConstantStream);
  }
  if (o.groups & kGroupBodies) {
    drawScales(p.truth.mass_scale, kNumRobotBodies, l.body_error, seed, kMassStream);
    drawScales(p.truth.inertia_scale, kNumRobotBodies, l.body_error, seed, kInertiaStream);
    drawScales(p.truth.com_scale, kNumRobotBodies, l.body_error, seed, kComStream);
  }
  SensorSettings& s = p.sensors;
  if (o.groups & kGroupEncoders) {
    s.encoder_bits = l.encoder_bits;
    s.joint_velocity = false;
  }
  if (o.groups & kGroupImu) {
    s.gyro_noise_density = l.gyro_noise_density;
    s.gyro_bias_max = l.gyro_bias_max;
    s.gyro_bias_walk = l.gyro_bias_walk;
    s.accel_noise_density = l.accel_noise_density;
    s.accel_bias_max = l.accel_bias_max;
    s.imu_pitch_noise = l.imu_pitch_noise;
  }
  if (o.groups & (kGroupImu | kGroupImuOffset)) {
    s.imu_offset_max = l.imu_offset_max;
    s.imu_offset_fixed = l.imu_offset_fixed;
    s.imu_offset_rad = l.imu_offset_rad;
    s.imu_offset_rad = drawImuOffset(s, seed);  // the same draw RobotSensors would make
    s.imu_offset_fixed = true;
  }
  if (o.groups & kGroupContacts) s.contact_bounce_s = l.contact_bounce_ms * 1e-3;
  if (o.groups & kGroupLatency) s.latency_ticks = l.latency_ticks;
  drawHarsh(o, given, seed, p);
  return p;
}

bool groundShaped(const RobotProfileOptions& o) {
  return (o.groups & kGroupGround) || o.levels.ground_slope_fixed ||
         (o.levels.ground_step_given && o.levels.ground_step_m > 0);
}

namespace {
// The harsh groups, each from its own stream (sil/ode/README.md, "Robot profiles": the ranges and
// their reasons). Nothing here touches what the realistic groups drew.
void drawHarsh(const RobotProfileOptions& o, const RobotProfileOptions& scales, std::uint64_t seed, RobotProfile& p) {
  const RobotLevels& l = o.levels;  // already scaled; what a level cannot say, scaled here
  PlantTruthErrors& t = p.truth;
  SensorSettings& s = p.sensors;
  if (groundShaped(o)) {
    std::mt19937_64 rng(streamSeed(seed, kGroundSlopeStream));
    const double drawn = uniform(rng, -l.ground_slope_max_deg, l.ground_slope_max_deg);  // drawn even when set
    t.slope_rad = (l.ground_slope_fixed ? l.ground_slope_deg : (o.groups & kGroupGround) ? drawn : 0.0) * kDeg;
    const double step = (l.ground_step_given || (o.groups & kGroupGround)) ? l.ground_step_m : 0.0;
    if (step > 0.0) {
      std::mt19937_64 steps(streamSeed(seed, kGroundStepStream));
      t.step_every_m = l.ground_step_every_m;
      t.segment_height_m[0] = 0.0;  // where the robot starts
      for (int i = 1; i < PlantTruthErrors::kMaxGroundSegments; ++i)
        t.segment_height_m[i] = t.segment_height_m[i - 1] + ((steps() & 1u) ? step : -step);
    }
  }
  if (o.groups & kGroupKinematics) {
    std::mt19937_64 rng(streamSeed(seed, kLinkLengthStream));
    const double e = l.link_length_error_m;
    for (int leg = 0; leg < 2; ++leg) {
      t.femur_length_delta_m[leg] = uniform(rng, -e, e);
      t.tibia_length_delta_m[leg] = uniform(rng, -e, e);
    }
    std::mt19937_64 enc(streamSeed(seed, kEncoderOffsetStream));
    for (double& offset : s.encoder_offset_rad)
      offset = uniform(enc, -l.encoder_offset_max_rad, l.encoder_offset_max_rad);
  }
  if (o.groups & kGroupPayloadGeometry) {
    std::mt19937_64 rng(streamSeed(seed, kPayloadGeometryStream));
    t.grasp_along_m = uniform(rng, -l.grasp_along_max_m, l.grasp_along_max_m);
    t.grasp_across_m = uniform(rng, -l.grasp_across_max_m, l.grasp_across_max_m);
    const double a = uniform(rng, 0.05, l.payload_box_max_m), b = uniform(rng, 0.05, l.payload_box_max_m);
    t.payload_inertia_per_kg_m2 = (a * a + b * b) / 12.0;  // a box of sides a, b about its centre, in the plane
    t.payload_inertia_per_kg_m2 *= scales.scaleOf(kGroupPayloadGeometry);  // the model's payload has none
  }
  if (o.groups & kGroupActuatorDynamics) {
    std::mt19937_64 rng(streamSeed(seed, kActuatorDynamicsStream));
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      const bool arm = j >= 4;  // physical joints 4, 5: shoulder, elbow
      t.breakaway_ratio[j] = scaledRatio(uniform(rng, 1.2, l.breakaway_ratio_max),
                                         scales.scaleOf(kGroupActuatorDynamics));  // stiction above Coulomb x K
      t.stribeck_velocity_radps[j] = uniform(rng, 0.02, 0.1);
      const double backlash = uniform(rng, l.backlash_max_deg / 3.0, l.backlash_max_deg) * kDeg;
      const double stiffness = (arm ? uniform(rng, 2e3, 6e3) : uniform(rng, 1e4, 3e4)) * l.gear_stiffness_scale;
      const double zeta = uniform(rng, 0.05, 0.1) * l.gear_damping_scale;
      const double rotor = arm ? 0.18 : 0.83;  // reflected rotor inertia, kg m^2 (model/actuators.h)
      t.no_load_speed_radps[j] = l.no_load_speed_radps * uniform(rng, 0.8, 1.2);
      if (l.gear_compliance) {
        t.backlash_rad[j] = backlash;
        t.gear_stiffness_Nm_per_rad[j] = stiffness;
        t.gear_damping_Nms[j] = 2.0 * zeta * std::sqrt(stiffness * rotor);
      }
    }
  }
  if (o.groups & kGroupActuatorDynamics) {
    // A geared motor's own encoder (its commutation and position sensor), read behind the gear;
    // quantized like the joint encoders when they are. Only on compliant gears: --rigid-gears keeps
    // the stream of the rigid actuators (realistic's, and harsh --rigid-gears before them).
    s.motor_encoders = l.motor_encoders && l.gear_compliance;
    s.motor_encoder_bits = (o.groups & kGroupEncoders) ? l.motor_encoder_bits : 0;
  }
  if (o.groups & kGroupImuHarsh) {
    std::mt19937_64 rng(streamSeed(seed, kImuHarshStream));
    // The true noise above the datasheet's the firmware's filter assumes (the imu group's levels).
    const double f = scaledRatio(uniform(rng, 1.5, l.imu_noise_factor_max), scales.scaleOf(kGroupImuHarsh));
    s.gyro_noise_density = l.gyro_noise_density * f;
    s.gyro_bias_walk = l.gyro_bias_walk * f;
    s.accel_noise_density = l.accel_noise_density * f;
    s.imu_pitch_noise = l.imu_pitch_noise * f;
    s.vibration_gyro_radps = uniform(rng, 0.5, 1.0) * l.imu_vibration_gyro_radps;
    s.vibration_accel_mps2 = uniform(rng, 0.5, 1.0) * l.imu_vibration_accel_mps2;
    s.vibration_hz = uniform(rng, 60.0, 150.0);
    s.vibration_decay_s = uniform(rng, 0.005, 0.02);
    for (double& m : s.accel_axis_misalignment_rad)
      m = uniform(rng, -l.imu_misalignment_max_rad, l.imu_misalignment_max_rad);
    s.gyro_drift_radps = uniform(rng, -l.imu_drift_gyro_radps, l.imu_drift_gyro_radps);
    for (double& d : s.accel_drift_mps2) d = uniform(rng, -l.imu_drift_accel_mps2, l.imu_drift_accel_mps2);
    s.drift_time_constant_s = uniform(rng, 30.0, 120.0);
  }
  if (o.groups & kGroupContactsHarsh) {
    std::mt19937_64 rng(streamSeed(seed, kContactsHarshStream));
    s.contact_threshold_N = uniform(rng, 0.4, 1.0) * l.contact_threshold_max_N;
    s.contact_lag_s = uniform(rng, 0.4, 1.0) * l.contact_lag_max_ms * 1e-3;
    s.contact_miss_prob = l.contact_miss_prob;
  }
  if (o.groups & kGroupSoftGround) {
    std::mt19937_64 rng(streamSeed(seed, kSoftGroundStream));
    const double k = l.soft_ground_stiffness_min_N_per_m * std::pow(10.0, uniform(rng, 0.0, 1.0));
    t.soft_ground_stiffness_N_per_m = k;
    t.soft_ground_damping_Ns_per_m = 2.0 * uniform(rng, 0.5, 1.0) * std::sqrt(k * kRobotMass_kg);
  }
}
}  // namespace

std::string groupNames(unsigned groups) {
  std::string out;
  for (const GroupName& g : kGroups)
    if (groups & g.bit) out += (out.empty() ? "" : ",") + std::string(g.name);
  return out.empty() ? "none" : out;
}

std::string robotProfileJson(const RobotProfile& p) {
  const SensorSettings& s = p.sensors;
  auto arr = [](const double* v, int n) { return json::array(std::vector<double>(v, v + n)); };
  std::ostringstream o;
  o << "{\"profile\": " << json::quoted(p.options.profile)
    << ", \"groups\": " << json::quoted(groupNames(p.options.groups)) << ", \"seed\": " << p.options.seed;
  if (p.options.scaled()) {  // only then: an unscaled profile's JSON stays what it was
    o << ", \"scale\": {";
    bool first = true;
    for (const GroupName& g : kGroups)
      if ((p.options.groups & g.bit) && p.options.scaleOf(g.bit) != 1.0) {
        o << (first ? "" : ", ") << json::quoted(g.name) << ": " << json::number(p.options.scaleOf(g.bit));
        first = false;
      }
    o << "}";
  }
  o << ", \"friction_scale\": " << arr(p.truth.friction_scale, 6)
    << ", \"torque_constant_scale\": " << arr(p.truth.torque_constant_scale, 6)
    << ", \"mass_scale\": " << arr(p.truth.mass_scale, 7) << ", \"inertia_scale\": " << arr(p.truth.inertia_scale, 7)
    << ", \"com_scale\": " << arr(p.truth.com_scale, 7) << ", \"encoder_bits\": " << s.encoder_bits
    << ", \"joint_velocity_on_bus\": " << (s.joint_velocity ? "true" : "false")
    << ", \"gyro_noise_density\": " << json::number(s.gyro_noise_density)
    << ", \"gyro_bias_max\": " << json::number(s.gyro_bias_max)
    << ", \"gyro_bias_walk\": " << json::number(s.gyro_bias_walk)
    << ", \"accel_noise_density\": " << json::number(s.accel_noise_density)
    << ", \"accel_bias_max\": " << json::number(s.accel_bias_max)
    << ", \"imu_pitch_noise\": " << json::number(s.imu_pitch_noise)
    << ", \"imu_offset_rad\": " << json::number(s.imu_offset_rad)
    << ", \"contact_bounce_s\": " << json::number(s.contact_bounce_s) << ", \"latency_ticks\": " << s.latency_ticks;
  // The harsh groups' draws, only when one is on (realistic's and ideal's JSON stay as they were).
  if ((p.options.groups & kHarshGroups) || groundShaped(p.options)) {
    const PlantTruthErrors& t = p.truth;
    o << ", \"ground_slope_deg\": " << json::number(t.slope_rad / kDeg)
      << ", \"ground_step_every_m\": " << json::number(t.step_every_m)
      << ", \"ground_segment_height_m\": " << arr(t.segment_height_m, 12)
      << ", \"femur_length_delta_m\": " << arr(t.femur_length_delta_m, 2)
      << ", \"tibia_length_delta_m\": " << arr(t.tibia_length_delta_m, 2)
      << ", \"encoder_offset_rad\": " << arr(s.encoder_offset_rad, 6)
      << ", \"grasp_along_m\": " << json::number(t.grasp_along_m)
      << ", \"grasp_across_m\": " << json::number(t.grasp_across_m)
      << ", \"payload_inertia_per_kg_m2\": " << json::number(t.payload_inertia_per_kg_m2)
      << ", \"breakaway_ratio\": " << arr(t.breakaway_ratio, 6)
      << ", \"stribeck_velocity_radps\": " << arr(t.stribeck_velocity_radps, 6)
      << ", \"backlash_rad\": " << arr(t.backlash_rad, 6)
      << ", \"gear_stiffness_Nm_per_rad\": " << arr(t.gear_stiffness_Nm_per_rad, 6)
      << ", \"gear_damping_Nms\": " << arr(t.gear_damping_Nms, 6)
      << ", \"no_load_speed_radps\": " << arr(t.no_load_speed_radps, 6)
      << ", \"motor_encoders\": " << (s.motor_encoders ? "true" : "false")
      << ", \"motor_encoder_bits\": " << s.motor_encoder_bits
      << ", \"vibration_gyro_radps\": " << json::number(s.vibration_gyro_radps)
      << ", \"vibration_accel_mps2\": " << json::number(s.vibration_accel_mps2)
      << ", \"vibration_hz\": " << json::number(s.vibration_hz)
      << ", \"vibration_decay_s\": " << json::number(s.vibration_decay_s)
      << ", \"accel_axis_misalignment_rad\": " << arr(s.accel_axis_misalignment_rad, 2)
      << ", \"gyro_drift_radps\": " << json::number(s.gyro_drift_radps)
      << ", \"accel_drift_mps2\": " << arr(s.accel_drift_mps2, 2)
      << ", \"drift_time_constant_s\": " << json::number(s.drift_time_constant_s)
      << ", \"contact_threshold_N\": " << json::number(s.contact_threshold_N)
      << ", \"contact_lag_s\": " << json::number(s.contact_lag_s)
      << ", \"contact_miss_prob\": " << json::number(s.contact_miss_prob)
      << ", \"soft_ground_stiffness_N_per_m\": " << json::number(t.soft_ground_stiffness_N_per_m)
      << ", \"soft_ground_damping_Ns_per_m\": " << json::number(t.soft_ground_damping_Ns_per_m);
  }
  o << "}";
  return o.str();
}

}  // namespace biped::sim
