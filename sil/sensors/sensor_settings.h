// Levels of the simulated robot's sensors. All zero (the default) is the ideal robot: exact
// angles, rates and pitch, no bounce, no latency. sil/robot_profile.h fills them from a profile;
// sil/ode/README.md ("Robot profiles") gives each number and its source.
#pragma once

#include <cstdint>

namespace biped::sim {

struct SensorSettings {
  int encoder_bits = 0;            // absolute joint encoders, 2 pi / 2^bits a count; 0: exact angles
  bool joint_velocity = true;      // the bus carries (exact) joint velocities
  double gyro_noise_density = 0;   // rad/s/sqrt(Hz), white
  double gyro_bias_max = 0;        // rad/s, turn-on bias uniform in [-max, max]
  double gyro_bias_walk = 0;       // rad/s/sqrt(s), bias random walk
  double accel_noise_density = 0;  // m/s^2/sqrt(Hz), white, each axis
  double accel_bias_max = 0;       // m/s^2, constant bias uniform in [-max, max], each axis
  double imu_pitch_noise = 0;      // rad RMS, white, on the IMU's own pitch output
  double imu_offset_max = 0;       // rad, mounting offset uniform in [-max, max]
  bool imu_offset_fixed = false;   // use imu_offset_rad instead of a draw
  double imu_offset_rad = 0;
  double contact_bounce_s = 0;     // the switch chatters this long after every true change
  int latency_ticks = 0;           // 0 or 1: samples reach the bus this many ticks late
};

// Independent random streams from one seed, one per sensor (so switching one sensor on or off
// never changes another's draws): splitmix64 of seed and the stream's index.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace biped::sim
