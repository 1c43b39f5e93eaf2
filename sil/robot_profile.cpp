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
constexpr GroupName kGroups[] = {{"actuators", kGroupActuators}, {"bodies", kGroupBodies},     {"encoders", kGroupEncoders},
                                 {"imu", kGroupImu},             {"imu-offset", kGroupImuOffset}, {"contacts", kGroupContacts},
                                 {"latency", kGroupLatency}};

// Streams of the truth draws (the sensors use 0-5 of the sensor seed, robot_sensors.cpp).
enum TruthStream : std::uint64_t { kFrictionStream = 100, kTorqueConstantStream, kMassStream, kInertiaStream, kComStream };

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
      error = "unknown robot group '" + item + "' (actuators, bodies, encoders, imu, imu-offset, contacts, latency, or none)";
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<cli::OptionSpec> robotProfileOptionSpecs() {
  return {{"robot", true, "robot profile: ideal (default: exact sensors, plant = model) or realistic (every group)", "NAME"},
          {"robot-groups", true, "instead of the profile's: actuators,bodies,encoders,imu,imu-offset,contacts,latency or none", "LIST"},
          {"robot-seed", true, "seed of every draw of the profile (default 1)", "N"},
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
          {"imu-offset-max", true, "imu, imu-offset: mounting offset drawn within +-this, rad (default 0.02; 0.05 stress)", "RAD"},
          {"imu-offset", true, "imu, imu-offset: this mounting offset exactly, rad (e.g. 0.05)", "RAD"},
          {"contact-bounce-ms", true, "contacts: switch bounce after touchdown and lift-off, ms (default 2)", "MS"},
          {"sensor-latency-ticks", true, "latency: ticks from sampling to publication, 0 or 1 (default 1)", "N"}};
}

bool parseRobotProfileOptions(cli::Args& args, RobotProfileOptions& o, std::string& error) {
  o = RobotProfileOptions{};
  o.profile = args.string("robot", "ideal");
  if (o.profile == "ideal") o.groups = 0;
  else if (o.profile == "realistic") o.groups = kAllGroups;
  else return (error = "--robot must be ideal or realistic (got '" + o.profile + "')"), false;
  if (args.has("robot-groups")) {
    if (!parseGroups(args.string("robot-groups"), o.groups, error)) return false;
    o.profile = "custom";  // the groups replace the profile's: say so in every report
  }
  double seed = 1;
  RobotLevels& l = o.levels;
  double bits = l.encoder_bits, latency = l.latency_ticks;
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
      !args.number("sensor-latency-ticks", latency, latency))
    return (error = args.error()), false;
  if (seed < 0 || seed != static_cast<double>(static_cast<std::int64_t>(seed)) || seed > 9e15)
    return (error = "--robot-seed must be a non-negative integer"), false;
  o.seed = static_cast<std::uint64_t>(seed);
  l.imu_offset_fixed = args.has("imu-offset");
  if (bits != static_cast<int>(bits) || bits < 8 || bits > 30) return (error = "--encoder-bits must be an integer in [8, 30]"), false;
  if (latency != 0 && latency != 1) return (error = "--sensor-latency-ticks must be 0 or 1"), false;
  l.encoder_bits = static_cast<int>(bits);
  l.latency_ticks = static_cast<int>(latency);
  for (double e : {l.friction_error, l.torque_constant_error, l.body_error})
    if (e < 0 || e >= 1) return (error = "--friction-error, --torque-constant-error and --body-error must be in [0, 1)"), false;
  for (double v : {l.gyro_noise_density, l.gyro_bias_max, l.gyro_bias_walk, l.accel_noise_density, l.accel_bias_max,
                   l.imu_pitch_noise, l.imu_offset_max, l.contact_bounce_ms})
    if (v < 0) return (error = "sensor levels must be >= 0"), false;
  if (std::abs(l.imu_offset_rad) > 0.5 || l.imu_offset_max > 0.5) return (error = "IMU offsets must be within 0.5 rad"), false;
  if (l.contact_bounce_ms > 50) return (error = "--contact-bounce-ms must be within [0, 50]"), false;
  // A level for a group that is off would silently do nothing: refuse it.
  struct Needs {
    const char* option;
    unsigned groups;
  };
  const Needs needs[] = {{"friction-error", kGroupActuators},     {"torque-constant-error", kGroupActuators},
                         {"body-error", kGroupBodies},            {"encoder-bits", kGroupEncoders},
                         {"gyro-noise", kGroupImu},               {"gyro-bias", kGroupImu},
                         {"gyro-bias-walk", kGroupImu},           {"accel-noise", kGroupImu},
                         {"accel-bias", kGroupImu},               {"imu-pitch-noise", kGroupImu},
                         {"imu-offset-max", kGroupImu | kGroupImuOffset}, {"imu-offset", kGroupImu | kGroupImuOffset},
                         {"contact-bounce-ms", kGroupContacts},   {"sensor-latency-ticks", kGroupLatency}};
  for (const Needs& n : needs)
    if (args.has(n.option) && (o.groups & n.groups) == 0)
      return (error = std::string("--") + n.option + " needs its group on (--robot realistic or --robot-groups)"), false;
  return true;
}

RobotProfile drawRobotProfile(const RobotProfileOptions& o) { return drawRobotProfile(o, o.seed); }

RobotProfile drawRobotProfile(const RobotProfileOptions& o, std::uint64_t seed) {
  RobotProfile p;
  p.options = o;
  p.options.seed = seed;
  p.sensor_seed = seed;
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
  return p;
}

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
  o << "{\"profile\": " << json::quoted(p.options.profile) << ", \"groups\": " << json::quoted(groupNames(p.options.groups))
    << ", \"seed\": " << p.options.seed << ", \"friction_scale\": " << arr(p.truth.friction_scale, 6)
    << ", \"torque_constant_scale\": " << arr(p.truth.torque_constant_scale, 6) << ", \"mass_scale\": " << arr(p.truth.mass_scale, 7)
    << ", \"inertia_scale\": " << arr(p.truth.inertia_scale, 7) << ", \"com_scale\": " << arr(p.truth.com_scale, 7)
    << ", \"encoder_bits\": " << s.encoder_bits << ", \"joint_velocity_on_bus\": " << (s.joint_velocity ? "true" : "false")
    << ", \"gyro_noise_density\": " << json::number(s.gyro_noise_density) << ", \"gyro_bias_max\": " << json::number(s.gyro_bias_max)
    << ", \"gyro_bias_walk\": " << json::number(s.gyro_bias_walk) << ", \"accel_noise_density\": " << json::number(s.accel_noise_density)
    << ", \"accel_bias_max\": " << json::number(s.accel_bias_max) << ", \"imu_pitch_noise\": " << json::number(s.imu_pitch_noise)
    << ", \"imu_offset_rad\": " << json::number(s.imu_offset_rad) << ", \"contact_bounce_s\": " << json::number(s.contact_bounce_s)
    << ", \"latency_ticks\": " << s.latency_ticks << "}";
  return o.str();
}

}  // namespace biped::sim
