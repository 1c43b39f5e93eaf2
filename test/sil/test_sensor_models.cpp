// The sensor models against their settings: noise levels (within a few percent over many
// samples), quantization, bias ranges, random-walk growth, contact bounce, latency, saturation,
// determinism per seed, and exact output with the ideal settings.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sensors/robot_sensors.h"

namespace biped::sim {
namespace {

constexpr double kRate = 1000.0;

struct Moments {
  double mean = 0.0, rms_about_mean = 0.0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.rms_about_mean += (x - m.mean) * (x - m.mean);
  m.rms_about_mean = std::sqrt(m.rms_about_mean / static_cast<double>(v.size()));
  return m;
}

TEST(SensorModels, EncoderQuantizesToSeventeenBitCounts) {
  const JointEncoder e(17);
  const double count = 2.0 * M_PI / 131072.0;
  EXPECT_DOUBLE_EQ(e.count(), count);
  EXPECT_NEAR(e.count(), 4.79e-5, 1e-7);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double angle = -1.5 + 3.0 * i / 100000.0 + 1e-7 * (i % 7);
    const double r = e.read(angle);
    worst = std::max(worst, std::abs(r - angle));
    EXPECT_NEAR(r / count, std::round(r / count), 1e-6);  // a whole number of counts
  }
  EXPECT_LE(worst, 0.5 * count * (1 + 1e-9));
  EXPECT_GT(worst, 0.49 * count);
  EXPECT_EQ(JointEncoder(0).read(0.123456789), 0.123456789);  // 0 bits: exact
}

TEST(SensorModels, GyroWhiteNoiseMatchesItsDensity) {
  Gyro g(1.7e-4, 0.0, 0.0, kRate, 7);
  std::vector<double> v(200000);
  for (double& x : v) x = g.read(0.3);
  const Moments m = moments(v);
  const double sigma = 1.7e-4 * std::sqrt(kRate);  // 5.4e-3 rad/s per sample at 1 kHz
  EXPECT_NEAR(g.sigma(), sigma, 1e-15);
  EXPECT_NEAR(m.rms_about_mean / sigma, 1.0, 0.02);
  EXPECT_NEAR(m.mean, 0.3, 4 * sigma / std::sqrt(200000.0));
}

TEST(SensorModels, GyroTurnOnBiasIsWithinItsRangeAndSpreadOverIt) {
  double lo = 1, hi = -1, sum = 0;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const Gyro g(0.0, 0.005, 0.0, kRate, seed);
    EXPECT_LE(std::abs(g.bias()), 0.005);
    lo = std::min(lo, g.bias());
    hi = std::max(hi, g.bias());
    sum += g.bias();
  }
  EXPECT_LT(lo, -0.0049);
  EXPECT_GT(hi, 0.0049);
  EXPECT_NEAR(sum / 2000, 0.0, 3 * 0.005 / std::sqrt(3.0 * 2000));  // uniform: sd = max / sqrt(3)
}

TEST(SensorModels, GyroBiasRandomWalkGrowsWithTheSquareRootOfTime) {
  // Var(b(T) - b(0)) = walk^2 T: over 400 runs of 4 s, within 15 % (chi-square, 400 samples: sd 7 %).
  const double walk = 5e-5, T = 4.0;
  double sum2 = 0, sum2_half = 0;
  const int runs = 400, n = static_cast<int>(T * kRate);
  for (int r = 0; r < runs; ++r) {
    Gyro g(0.0, 0.005, walk, kRate, 1000 + static_cast<std::uint64_t>(r));
    const double b0 = g.bias();
    for (int i = 0; i < n; ++i) {
      g.read(0.0);
      if (i == n / 2 - 1) sum2_half += (g.bias() - b0) * (g.bias() - b0);
    }
    sum2 += (g.bias() - b0) * (g.bias() - b0);
  }
  EXPECT_NEAR(std::sqrt(sum2 / runs) / (walk * std::sqrt(T)), 1.0, 0.15);
  EXPECT_NEAR(std::sqrt(sum2_half / runs) / (walk * std::sqrt(T / 2)), 1.0, 0.15);
}

TEST(SensorModels, AccelerometerNoiseBiasAndSaturation) {
  Accelerometer a(6e-4, 0.0, kRate, 3);
  std::vector<double> vx(200000), vz(200000);
  for (std::size_t i = 0; i < vx.size(); ++i) {
    double out[2];
    a.read({1.0, 9.81}, out);
    vx[i] = out[0];
    vz[i] = out[1];
  }
  const double sigma = 6e-4 * std::sqrt(kRate);  // 0.019 m/s^2 per sample
  EXPECT_NEAR(moments(vx).rms_about_mean / sigma, 1.0, 0.02);
  EXPECT_NEAR(moments(vz).rms_about_mean / sigma, 1.0, 0.02);
  EXPECT_NEAR(moments(vz).mean, 9.81, 4 * sigma / std::sqrt(200000.0));
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const Accelerometer b(0.0, 0.05, kRate, seed);
    EXPECT_LE(std::abs(b.bias()[0]), 0.05);
    EXPECT_LE(std::abs(b.bias()[1]), 0.05);
    EXPECT_NE(b.bias()[0], b.bias()[1]);
  }
  double out[2];
  Accelerometer(0.0, 0.0, kRate, 1).read({900.0, -900.0}, out);  // a touchdown spike
  EXPECT_EQ(out[0], kAccelFullScale);
  EXPECT_EQ(out[1], -kAccelFullScale);
}

TEST(SensorModels, SpecificForceIsGravityAtRestInTheImuFrame) {
  SpecificForce f;
  double out[2];
  const double pitch = 0.2;
  f.update({0.5, 0.0}, 0.000, pitch, out);
  f.update({0.5, 0.0}, 0.001, pitch, out);  // constant velocity: no acceleration
  EXPECT_NEAR(out[0], -9.81 * std::sin(pitch), 1e-12);
  EXPECT_NEAR(out[1], 9.81 * std::cos(pitch), 1e-12);
  f.update({0.5, -0.00981}, 0.002, 0.0, out);  // free fall: a = -g, reads zero
  EXPECT_NEAR(out[0], 0.0, 1e-9);
  EXPECT_NEAR(out[1], 0.0, 1e-9);
}

TEST(SensorModels, ImuPitchNoiseAndMountingOffset) {
  ImuPitch p(3.5e-3, 0.02, 11);
  std::vector<double> v(200000);
  for (double& x : v) x = p.read(0.1);
  EXPECT_NEAR(moments(v).rms_about_mean / 3.5e-3, 1.0, 0.02);
  EXPECT_NEAR(moments(v).mean, 0.12, 4 * 3.5e-3 / std::sqrt(200000.0));
  SensorSettings s;
  s.imu_offset_max = 0.02;
  double lo = 1, hi = -1;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const double o = drawImuOffset(s, seed);
    EXPECT_LE(std::abs(o), 0.02);
    lo = std::min(lo, o);
    hi = std::max(hi, o);
  }
  EXPECT_LT(lo, -0.0195);
  EXPECT_GT(hi, 0.0195);
  s.imu_offset_max = 0.05;  // the stress level
  EXPECT_GT(std::abs(drawImuOffset(s, 5)), 0.0);
  s.imu_offset_fixed = true;
  s.imu_offset_rad = 0.05;
  EXPECT_EQ(drawImuOffset(s, 5), 0.05);
}

// Bounce: after each true change the switch is random for 2 ms, then reads the truth.
void checkBounce(double rate_hz) {
  const double dt = 1.0 / rate_hz;
  ContactSwitch sw(2e-3, 21);
  int in_window = 0, in_window_wrong = 0, after_window_wrong = 0, wrong_before_any_edge = 0;
  const int period = static_cast<int>(std::lround(0.05 * rate_hz));  // a change every 50 ms
  for (int k = 0; k < 2000 * period; ++k) {
    const double t = k * dt;
    const bool truth = (k / period) % 2 == 1;  // touchdown, lift-off, touchdown, ...
    const bool read = sw.read(truth, t);
    const double since_edge = (k % period) * dt;
    if (k < period) {
      wrong_before_any_edge += read != truth;
    } else if (since_edge < 2e-3 - 1e-9) {
      ++in_window;
      in_window_wrong += read != truth;
    } else {
      after_window_wrong += read != truth;
    }
  }
  EXPECT_EQ(wrong_before_any_edge, 0);
  EXPECT_EQ(after_window_wrong, 0) << "reads the truth from 2 ms after every edge on";
  EXPECT_EQ(in_window, static_cast<int>(std::lround(2e-3 * rate_hz)) * 1999);
  EXPECT_NEAR(static_cast<double>(in_window_wrong) / in_window, 0.5, 0.05) << "random within the 2 ms";
}
TEST(SensorModels, ContactSwitchBouncesForTwoMillisecondsAtTouchdownAndLiftOff) {
  checkBounce(1000.0);
  checkBounce(10000.0);
}

SensorTruth truthAt(int k) {
  SensorTruth t;
  t.time_s = 1e-3 * k;
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    t.joint_position[j] = 0.1 * j + 0.01 * std::sin(0.01 * k + j);
    t.joint_velocity[j] = 0.01 * std::cos(0.01 * k + j);
  }
  t.torso_pitch = 0.05 * std::sin(0.003 * k);
  t.torso_pitch_rate = 0.15 * std::cos(0.003 * k);
  t.imu_velocity[0] = 0.6 + 0.1 * std::sin(0.02 * k);
  t.imu_velocity[1] = 0.05 * std::cos(0.02 * k);
  t.foot_contact[0] = (k / 500) % 2 == 0;
  t.foot_contact[1] = !t.foot_contact[0];
  return t;
}

SensorSettings realistic() {
  SensorSettings s;
  s.encoder_bits = 17;
  s.joint_velocity = false;
  s.gyro_noise_density = 1.7e-4;
  s.gyro_bias_max = 0.005;
  s.gyro_bias_walk = 5e-5;
  s.accel_noise_density = 6e-4;
  s.accel_bias_max = 0.05;
  s.imu_pitch_noise = 3.5e-3;
  s.imu_offset_max = 0.02;
  s.contact_bounce_s = 2e-3;
  s.latency_ticks = 1;
  return s;
}

TEST(RobotSensors, IdealSettingsGiveTheTruthExactly) {
  RobotSensors ideal(SensorSettings{}, kRate, 1);
  for (int k = 0; k < 3000; ++k) {
    const SensorTruth t = truthAt(k);
    const SensedState s = ideal.sample(t);
    ASSERT_TRUE(s.has_joint_velocity);
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      ASSERT_EQ(s.joint_position[j], t.joint_position[j]);
      ASSERT_EQ(s.joint_velocity[j], t.joint_velocity[j]);
    }
    ASSERT_EQ(s.torso_pitch, t.torso_pitch);
    ASSERT_EQ(s.torso_pitch_rate, t.torso_pitch_rate);
    ASSERT_EQ(s.foot_contact[0], t.foot_contact[0]);
    ASSERT_EQ(s.time_s, t.time_s);
  }
  EXPECT_EQ(ideal.gyroBias(), 0.0);
  EXPECT_EQ(ideal.imuOffset(), 0.0);
}

TEST(RobotSensors, OneTickOfLatency) {
  SensorSettings s;
  s.latency_ticks = 1;
  RobotSensors late(s, kRate, 1);
  SensorTruth previous = truthAt(0);
  for (int k = 0; k < 100; ++k) {
    const SensorTruth t = truthAt(k);
    const SensedState out = late.sample(t);
    EXPECT_EQ(out.joint_position[2], previous.joint_position[2]) << "tick " << k;  // the sample of the tick before
    EXPECT_EQ(out.torso_pitch, previous.torso_pitch);
    EXPECT_EQ(out.time_s, t.time_s);  // stamped when published
    previous = t;
  }
}

TEST(RobotSensors, DeterministicPerSeedAndEachSensorOnItsOwnStream) {
  auto run = [](const SensorSettings& s, std::uint64_t seed) {
    RobotSensors r(s, kRate, seed);
    std::vector<double> out;
    for (int k = 0; k < 2000; ++k) {
      const SensedState x = r.sample(truthAt(k));
      out.insert(out.end(), {x.joint_position[1], x.torso_pitch, x.torso_pitch_rate, x.accel[0], x.accel[1],
                             static_cast<double>(x.foot_contact[0]), static_cast<double>(x.foot_contact[1])});
    }
    return out;
  };
  const SensorSettings s = realistic();
  EXPECT_EQ(run(s, 42), run(s, 42));
  EXPECT_NE(run(s, 42), run(s, 43));
  // Turning the contacts' bounce off does not change the gyro's draws.
  SensorSettings no_bounce = s;
  no_bounce.contact_bounce_s = 0;
  const std::vector<double> a = run(s, 42), b = run(no_bounce, 42);
  for (std::size_t i = 2; i < a.size(); i += 7) ASSERT_EQ(a[i], b[i]);
  RobotSensors r(s, kRate, 42);
  EXPECT_LE(std::abs(r.imuOffset()), 0.02);
  EXPECT_LE(std::abs(r.gyroBias()), 0.005);
  EXPECT_FALSE(r.sample(truthAt(0)).has_joint_velocity);
}

}  // namespace
}  // namespace biped::sim
