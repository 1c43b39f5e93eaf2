#include "sensors/robot_sensors.h"

#include <random>

namespace biped::sim {
namespace {

// Random streams (sensor_settings.h, streamSeed).
enum Stream : std::uint64_t { kGyroStream, kAccelStream, kPitchStream, kOffsetStream, kLeftContactStream, kRightContactStream };

}  // namespace

double drawImuOffset(const SensorSettings& s, std::uint64_t seed) {
  if (s.imu_offset_fixed) return s.imu_offset_rad;
  if (!(s.imu_offset_max > 0.0)) return 0.0;
  std::mt19937_64 rng(streamSeed(seed, kOffsetStream));
  return std::uniform_real_distribution<double>(-s.imu_offset_max, s.imu_offset_max)(rng);
}

RobotSensors::RobotSensors(const SensorSettings& s, double rate_hz, std::uint64_t seed)
    : settings_(s),
      encoder_(s.encoder_bits),
      gyro_(s.gyro_noise_density, s.gyro_bias_max, s.gyro_bias_walk, rate_hz, streamSeed(seed, kGyroStream)),
      accel_(s.accel_noise_density, s.accel_bias_max, rate_hz, streamSeed(seed, kAccelStream)),
      pitch_(s.imu_pitch_noise, drawImuOffset(s, seed), streamSeed(seed, kPitchStream)),
      contact_{ContactSwitch(s.contact_bounce_s, streamSeed(seed, kLeftContactStream)),
               ContactSwitch(s.contact_bounce_s, streamSeed(seed, kRightContactStream))},
      delay_(s.latency_ticks) {}

SensedState RobotSensors::sample(const SensorTruth& t) {
  SensedState s;
  s.time_s = t.time_s;
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    s.joint_position[j] = encoder_.read(t.joint_position[j]);
    s.joint_velocity[j] = settings_.joint_velocity ? t.joint_velocity[j] : 0.0;
  }
  s.has_joint_velocity = settings_.joint_velocity;
  s.torso_pitch = pitch_.read(t.torso_pitch);
  s.torso_pitch_rate = gyro_.read(t.torso_pitch_rate);
  double f[2];
  specific_force_.update(t.imu_velocity, t.time_s, t.torso_pitch + pitch_.offset(), f);
  accel_.read(f, s.accel);
  for (int leg = 0; leg < 2; ++leg) s.foot_contact[leg] = contact_[leg].read(t.foot_contact[leg], t.time_s);
  SensedState out = delay_.push(s);
  out.time_s = t.time_s;  // stamped when published: the firmware does not know the data is old
  return out;
}

}  // namespace biped::sim
