// Joint velocities from encoder positions: a second-order low-pass differentiator per joint,
// H(s) = wc^2 s / (s^2 + 2 zeta wc s + wc^2), discretized with the bilinear transform at the tick
// rate (not prewarped: prewarping at wc would scale the low-frequency derivative by 1 - (wc T)^2/12,
// 1.2% at 60 Hz and 1 kHz; unwarped, ramps come out exact and the cutoff moves by that much). Below the cutoff it is a derivative delayed by 2 zeta / wc (3.8 ms at
// 60 Hz, zeta = 0.707: the ATRIAS choice of a 60 Hz two-pole low-pass after the difference, done
// as one filter); above it, encoder quantization and noise are cut at 40 dB/decade. Coefficients
// are computed once; the tick is a few multiply-adds per joint, no allocation.
#pragma once

#include <cmath>

namespace biped {

struct VelocityFilterSettings {
  double rate_hz = 1000.0;   // the tick rate the coefficients are designed for
  double cutoff_hz = 60.0;
  double damping = 0.70710678118654752;
};

template <int N> class JointVelocityFilter {
 public:
  explicit JointVelocityFilter(const VelocityFilterSettings& s = VelocityFilterSettings{}) { design(s); }

  void design(const VelocityFilterSettings& s) {
    const double wc = 2.0 * M_PI * s.cutoff_hz;
    const double k = 2.0 * s.rate_hz;  // bilinear: s = k (1 - 1/z) / (1 + 1/z)
    const double a0 = k * k + 2.0 * s.damping * wc * k + wc * wc;
    b0_ = wc * wc * k / a0;  // b1 = 0, b2 = -b0
    a1_ = (2.0 * wc * wc - 2.0 * k * k) / a0;
    a2_ = (k * k - 2.0 * s.damping * wc * k + wc * wc) / a0;
    delay_s_ = 2.0 * s.damping / wc;
    primed_ = false;
  }

  // Starts at rest at these positions (or with known velocities).
  void reset(const double* position, const double* velocity = nullptr) {
    for (int j = 0; j < N; ++j) {
      x1_[j] = x2_[j] = position[j];
      y1_[j] = y2_[j] = velocity ? velocity[j] : 0.0;
    }
    primed_ = true;
  }

  // One tick of positions; writes the velocities. The first call primes the filter at rest.
  void update(const double* position, double* velocity) {
    if (!primed_) reset(position);
    for (int j = 0; j < N; ++j) {
      const double y = b0_ * (position[j] - x2_[j]) - a1_ * y1_[j] - a2_ * y2_[j];
      x2_[j] = x1_[j];
      x1_[j] = position[j];
      y2_[j] = y1_[j];
      y1_[j] = y;
      velocity[j] = y;
    }
  }

  double lowFrequencyDelay() const { return delay_s_; }  // s

 private:
  double b0_ = 0, a1_ = 0, a2_ = 0, delay_s_ = 0;
  double x1_[N] = {}, x2_[N] = {}, y1_[N] = {}, y2_[N] = {};
  bool primed_ = false;
};

}  // namespace biped
