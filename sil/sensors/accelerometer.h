// A two-axis accelerometer (the IMU's x and z): the specific force plus a constant bias per axis
// drawn once, plus white noise (per-sample sigma = density * sqrt(rate)), saturated at a 16 g
// full scale (touchdown spikes of the finite-differenced truth reach several hundred m/s^2).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace biped::sim {

inline constexpr double kAccelFullScale = 16.0 * 9.80665;  // m/s^2

class Accelerometer {
 public:
  Accelerometer(double noise_density, double bias_max, double rate_hz, std::uint64_t seed)
      : sigma_(noise_density * std::sqrt(rate_hz)), rng_(seed) {
    for (double& b : bias_)
      b = bias_max > 0.0 ? std::uniform_real_distribution<double>(-bias_max, bias_max)(rng_) : 0.0;
  }
  void read(const double (&specific_force)[2], double (&out)[2]) {
    for (int i = 0; i < 2; ++i) {
      const double v = specific_force[i] + bias_[i] + (sigma_ > 0.0 ? sigma_ * normal_(rng_) : 0.0);
      out[i] = std::clamp(v, -kAccelFullScale, kAccelFullScale);
    }
  }
  const double (&bias() const)[2] { return bias_; }
  double sigma() const { return sigma_; }

 private:
  double sigma_;
  double bias_[2] = {0.0, 0.0};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace biped::sim
