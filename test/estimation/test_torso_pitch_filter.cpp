// The torso pitch filter on synthetic sensors with the data-sheet numbers of issue 11's IMU
// (gyro 1.7e-4 rad/s/sqrt(Hz), turn-on bias within +-0.005 rad/s, bias walk 5e-5 rad/s/sqrt(s);
// IMU pitch noise 3.5e-3 rad, mounting offset within +-0.05 rad, the stress level), and the toe
// line once a step. Judged over 20 seeds, each seed on its own (no average hides a bad one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "estimation/toe_line_pitch.h"
#include "estimation/torso_pitch_filter.h"
#include "gait_library.h"
#include "model/model.h"

namespace biped {
namespace {

struct RunErrors {
  double pitch_rms = 0.0, bias_error = 0.0, offset_error = 0.0, rate_rms = 0.0;
};

RunErrors runSynthetic(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 1e-3, step = 0.755, settle = 10.0, end = 20.0;
  double bias = 0.005 * u(rng);
  const double offset = 0.05 * u(rng);
  const double phase = 3.0 * u(rng);
  auto truth = [&](double t) { return 0.05 + 0.04 * std::sin(2 * M_PI * t / step + phase); };
  auto truth_rate = [&](double t) { return 0.04 * 2 * M_PI / step * std::cos(2 * M_PI * t / step + phase); };
  TorsoPitchFilter f;
  f.reset(truth(0.0) + offset + 3.5e-3 * n(rng));
  double sq = 0.0, sq_rate = 0.0;
  int count = 0;
  double next_fix = step;
  for (double t = dt; t <= end; t += dt) {
    bias += 5e-5 * std::sqrt(dt) * n(rng);
    const double gyro = truth_rate(t) + bias + 1.7e-4 / std::sqrt(dt) * n(rng);
    const double imu = truth(t) + offset + 3.5e-3 * n(rng);
    EXPECT_TRUE(f.tick(dt, gyro, imu));
    if (t >= next_fix) {
      f.toeLineFix(truth(t) + 1e-4 * n(rng));
      next_fix += step;
    }
    if (t > settle) {
      sq += std::pow(f.pitch() - truth(t), 2);
      sq_rate += std::pow(f.pitchRate() - truth_rate(t), 2);
      ++count;
    }
  }
  return {std::sqrt(sq / count), std::abs(f.gyroBias() - bias), std::abs(f.mountingOffset() - offset),
          std::sqrt(sq_rate / count)};
}

TEST(TorsoPitchFilter, EstimatesPitchBiasAndOffsetOverSeeds) {
  double worst_pitch = 0, worst_bias = 0, worst_offset = 0, worst_rate = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RunErrors e = runSynthetic(seed);
    worst_pitch = std::max(worst_pitch, e.pitch_rms);
    worst_bias = std::max(worst_bias, e.bias_error);
    worst_offset = std::max(worst_offset, e.offset_error);
    worst_rate = std::max(worst_rate, e.rate_rms);
    // Per seed: the pitch within 1 mrad RMS after 10 s (the offset alone is up to 50 mrad), the
    // offset within 1 mrad, the bias within 0.5 mrad/s of its 5 mrad/s range.
    EXPECT_LT(e.pitch_rms, 1e-3) << "seed " << seed;
    EXPECT_LT(e.offset_error, 1e-3) << "seed " << seed;
    EXPECT_LT(e.bias_error, 5e-4) << "seed " << seed;
  }
  std::printf(
      "20 seeds, worst: pitch RMS %.2e rad, offset error %.2e rad, bias error %.2e rad/s, rate RMS %.2e rad/s\n",
      worst_pitch, worst_offset, worst_bias, worst_rate);
}

TEST(TorsoPitchFilter, SkipsBadInput) {
  TorsoPitchFilter f;
  f.reset(0.1);
  EXPECT_FALSE(f.tick(0.0, 0.0, 0.1));
  EXPECT_FALSE(f.tick(1e-3, std::nan(""), 0.1));
  EXPECT_FALSE(f.tick(1e-3, 0.0, INFINITY));
  EXPECT_FALSE(f.toeLineFix(std::nan("")));
  EXPECT_TRUE(std::isfinite(f.pitch()));
  EXPECT_DOUBLE_EQ(f.pitch(), 0.1);
}

TEST(TorsoPitchFilter, ResetForgetsThePreviousRunsRate) {
  TorsoPitchFilter f;
  f.reset(0.1, 0.0);
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(f.tick(1e-3, 2.0, 0.1 + 2e-3 * i));
  EXPECT_GT(f.pitchRate(), 1.5);
  f.reset(0.05, -0.3);  // a re-arm: the rate before the first tick is the new gyro reading
  EXPECT_DOUBLE_EQ(f.pitchRate(), -0.3);
  EXPECT_DOUBLE_EQ(f.pitch(), 0.05);
  EXPECT_DOUBLE_EQ(f.gyroBias(), 0.0);
}

TEST(ToeLinePitch, RecoversTheTorsoPitchWhenBothToesAreDown) {
  // Every gait's post-impact fixed point has both toes on the ground.
  for (int r = 0; r < gains::kGaitCount; ++r) {
    const Vec7<double> q = Eigen::Map<const Vec7<double>>(gains::kGaits[r].fixed_point);
    EXPECT_NEAR(toeLinePitch(q), q[kTorsoPitch], 1e-9) << "gait " << r;
  }
  // Any legs: the returned pitch puts the swing toe at the stance toe's height.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> a(-0.6, 0.6), knee(0.0, 0.8);
  for (int n = 0; n < 100; ++n) {
    Vec7<double> q;
    q << a(rng), knee(rng), a(rng), knee(rng), a(rng), -knee(rng), 0.0;
    const double pitch = toeLinePitch(q);
    q[kTorsoPitch] = pitch;
    const Vec2<double> toe = pointPosition<double>(pinned::kSwingToe, LinkTrig<double>(q, Vec7<double>::Zero()));
    EXPECT_NEAR(toe[1], 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace biped
