// A rate gyro about the pitch axis, sampled at a fixed rate: white noise (per-sample sigma =
// density * sqrt(rate)), a turn-on bias drawn once, and a bias random walk (per-sample step =
// walk * sqrt(1 / rate)), saturated at a 2000 deg/s full scale.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace biped::sim {

inline constexpr double kGyroFullScale = 2000.0 * M_PI / 180.0;  // rad/s

class Gyro {
 public:
  Gyro(double noise_density, double bias_max, double bias_walk, double rate_hz, std::uint64_t seed)
      : sigma_(noise_density * std::sqrt(rate_hz)), walk_step_(bias_walk / std::sqrt(rate_hz)), rng_(seed) {
    bias_ = bias_max > 0.0 ? std::uniform_real_distribution<double>(-bias_max, bias_max)(rng_) : 0.0;
  }
  // The next sample of the true rate; the bias walks before each sample.
  double read(double rate) {
    if (walk_step_ > 0.0) bias_ += walk_step_ * normal_(rng_);
    return std::clamp(rate + bias_ + (sigma_ > 0.0 ? sigma_ * normal_(rng_) : 0.0), -kGyroFullScale, kGyroFullScale);
  }
  double bias() const { return bias_; }
  double sigma() const { return sigma_; }

 private:
  double sigma_, walk_step_;
  double bias_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace biped::sim
