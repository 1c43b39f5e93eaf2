// The joint velocity filter: exact on ramps after it settles, the documented delay and gain on a
// 2 Hz sine (a step's content), and what it leaves of 17-bit encoder quantization.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/joint_velocity_filter.h"

namespace biped {
namespace {

constexpr double kCount = 2.0 * M_PI / 131072.0;  // 17-bit encoder

TEST(JointVelocityFilter, FollowsARampExactly) {
  JointVelocityFilter<2> f;
  double p[2] = {0.1, -0.2}, v[2];
  f.reset(p);
  for (int k = 1; k <= 200; ++k) {
    p[0] = 0.1 + 1.5 * k * 1e-3;
    p[1] = -0.2 - 3.0 * k * 1e-3;
    f.update(p, v);
  }
  EXPECT_NEAR(v[0], 1.5, 1e-6);
  EXPECT_NEAR(v[1], -3.0, 1e-6);
}

TEST(JointVelocityFilter, DelayAndGainAtStepFrequencies) {
  JointVelocityFilter<1> f;
  const double w = 2 * M_PI * 2.0, dt = 1e-3;
  double p = 0.0, v = 0.0, worst = 0.0, worst_delayed = 0.0;
  f.reset(&p);
  for (int k = 1; k <= 3000; ++k) {
    const double t = k * dt;
    p = 0.3 * std::sin(w * t);
    f.update(&p, &v);
    if (t > 1.0) {
      worst = std::max(worst, std::abs(v - 0.3 * w * std::cos(w * t)));
      worst_delayed = std::max(worst_delayed, std::abs(v - 0.3 * w * std::cos(w * (t - f.lowFrequencyDelay()))));
    }
  }
  std::printf("2 Hz sine, amplitude 3.77 rad/s: error %.3e rad/s, against the delayed derivative (%.2f ms) %.3e\n",
              worst, 1e3 * f.lowFrequencyDelay(), worst_delayed);
  EXPECT_NEAR(f.lowFrequencyDelay(), 1.125e-3, 1e-5);  // 2 zeta / wc at the default 200 Hz
  EXPECT_LT(worst_delayed, 0.01 * worst);              // the error is the documented delay, nothing else
}

TEST(JointVelocityFilter, QuantizationNoiseIsSmall) {
  JointVelocityFilter<1> f;
  double p = 0.0, v = 0.0, sq = 0.0, raw_sq = 0.0, last = 0.0;
  int n = 0;
  f.reset(&p);
  for (int k = 1; k <= 5000; ++k) {
    const double t = k * 1e-3;
    const double truth = 0.4 * std::sin(2 * M_PI * 1.3 * t) + 0.7 * t;
    p = std::round(truth / kCount) * kCount;
    f.update(&p, &v);
    const double raw = (p - last) / 1e-3;
    last = p;
    if (t > 0.5) {
      const double rate = 0.4 * 2 * M_PI * 1.3 * std::cos(2 * M_PI * 1.3 * (t - f.lowFrequencyDelay())) + 0.7;
      sq += (v - rate) * (v - rate);
      raw_sq += std::pow(raw - (0.4 * 2 * M_PI * 1.3 * std::cos(2 * M_PI * 1.3 * (t - 5e-4)) + 0.7), 2);
      ++n;
    }
  }
  const double rms = std::sqrt(sq / n), raw_rms = std::sqrt(raw_sq / n);
  std::printf("17-bit quantization: velocity error RMS %.2e rad/s filtered, %.2e rad/s raw difference\n", rms, raw_rms);
  // 200 Hz (measured 7.6e-3 against 2.0e-2 raw): a lower cutoff smooths more and delays more.
  EXPECT_LT(rms, 0.5 * raw_rms);
  EXPECT_LT(rms, 1e-2);
}

}  // namespace
}  // namespace biped
