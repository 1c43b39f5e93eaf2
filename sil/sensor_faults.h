// Optional sensor imperfections of the SIL plant (all off by default): Gaussian noise on joint
// angles and rates, encoder quantization, and a one-tick delay of the published state.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "io/sensed_state.h"

namespace biped::sim {

struct SensorFaultOptions {
  double angle_noise_rad = 0.0;
  double rate_noise_radps = 0.0;
  double quantization_rad = 0.0;  // encoder resolution
  int latency_ticks = 0;          // 0 or 1
  std::uint64_t seed = 1;
};

class SensorFaults {
 public:
  explicit SensorFaults(const SensorFaultOptions& o) : o_(o), rng_(o.seed) {}

  SensedState apply(const SensedState& truth) {
    SensedState s = truth;
    std::normal_distribution<double> n(0.0, 1.0);
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      if (o_.angle_noise_rad > 0) s.joint_position[j] += o_.angle_noise_rad * n(rng_);
      if (o_.rate_noise_radps > 0) s.joint_velocity[j] += o_.rate_noise_radps * n(rng_);
      if (o_.quantization_rad > 0) s.joint_position[j] = o_.quantization_rad * std::round(s.joint_position[j] / o_.quantization_rad);
    }
    if (o_.angle_noise_rad > 0) s.torso_pitch += o_.angle_noise_rad * n(rng_);
    if (o_.rate_noise_radps > 0) s.torso_pitch_rate += o_.rate_noise_radps * n(rng_);
    if (o_.latency_ticks <= 0) return s;
    const SensedState out = have_previous_ ? previous_ : s;
    previous_ = s;
    have_previous_ = true;
    return out;
  }

 private:
  SensorFaultOptions o_;
  std::mt19937_64 rng_;
  SensedState previous_{};
  bool have_previous_ = false;
};

}  // namespace biped::sim
