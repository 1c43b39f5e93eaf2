// Optional sensor and transport imperfections of the SIL plant (all off by default), for fault
// injection: joint noise, encoder quantization, one-tick latency, IMU bias and noise, NaN
// dropouts of one joint, an encoder glitch (a jump for one tick), and on the bus: message loss,
// duplication, reordering and delay spikes. Deterministic for a given seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "sensing/sensed_state.h"
#include "sensors/sample_delay.h"

namespace biped::sim {

struct SensorFaultOptions {
  double angle_noise_rad = 0.0;
  double rate_noise_radps = 0.0;
  double quantization_rad = 0.0;  // encoder resolution
  int latency_ticks = 0;          // 0 or 1
  double imu_bias_rad = 0.0;      // constant torso pitch offset
  double imu_noise_rad = 0.0;     // torso pitch noise (rate noise scaled by 10)
  double nan_dropout_prob = 0.0;  // per tick: a dropout of nan_dropout_ticks starts
  int nan_dropout_ticks = 5;
  std::int64_t glitch_tick = -1;  // at this tick one encoder (left knee) jumps by glitch_rad
  double glitch_rad = 0.0;
  std::uint64_t seed = 1;
};

struct TransportFaultOptions {
  double loss_prob = 0.0;
  double duplicate_prob = 0.0;
  double reorder_prob = 0.0;      // realtime only: the state is sent after the next one
  double delay_spike_prob = 0.0;  // per tick: the publication waits delay_spike_ms
  double delay_spike_ms = 0.0;
  std::uint64_t seed = 2;
};

class SensorFaults {
 public:
  explicit SensorFaults(const SensorFaultOptions& o) : o_(o), rng_(o.seed), latency_(o.latency_ticks) {}

  // Returns the published state for this tick; `faulted` tells whether anything was altered.
  SensedState apply(const SensedState& truth, std::int64_t tick, bool& faulted) {
    SensedState s = truth;
    faulted = false;
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      if (o_.angle_noise_rad > 0) s.joint_position[j] += o_.angle_noise_rad * n(rng_);
      if (o_.rate_noise_radps > 0) s.joint_velocity[j] += o_.rate_noise_radps * n(rng_);
      if (o_.quantization_rad > 0) s.joint_position[j] = o_.quantization_rad * std::round(s.joint_position[j] / o_.quantization_rad);
    }
    if (o_.angle_noise_rad > 0) s.torso_pitch += o_.angle_noise_rad * n(rng_);
    if (o_.rate_noise_radps > 0) s.torso_pitch_rate += o_.rate_noise_radps * n(rng_);
    if (o_.imu_bias_rad != 0 || o_.imu_noise_rad > 0) {
      s.torso_pitch += o_.imu_bias_rad + o_.imu_noise_rad * n(rng_);
      s.torso_pitch_rate += 10.0 * o_.imu_noise_rad * n(rng_);
      faulted = true;
    }
    if (dropout_left_ == 0 && o_.nan_dropout_prob > 0 && u(rng_) < o_.nan_dropout_prob) dropout_left_ = o_.nan_dropout_ticks;
    if (dropout_left_ > 0) {
      s.joint_velocity[kRightKneeJoint] = std::numeric_limits<double>::quiet_NaN();
      --dropout_left_;
      faulted = true;
    }
    if (tick == o_.glitch_tick) {
      s.joint_position[kLeftKneeJoint] += o_.glitch_rad;
      faulted = true;
    }
    return latency_.push(s);
  }

 private:
  SensorFaultOptions o_;
  std::mt19937_64 rng_;
  SampleDelay<SensedState> latency_;  // the same one-tick delay as the robot profile's latency group
  int dropout_left_ = 0;
};

// Decides, per published state, what the bus does with it.
class TransportFaults {
 public:
  explicit TransportFaults(const TransportFaultOptions& o) : o_(o), rng_(o.seed) {}
  struct Decision {
    bool drop = false, duplicate = false, reorder = false;
    double delay_ms = 0.0;
  };
  Decision next() {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Decision d;
    d.drop = o_.loss_prob > 0 && u(rng_) < o_.loss_prob;
    d.duplicate = !d.drop && o_.duplicate_prob > 0 && u(rng_) < o_.duplicate_prob;
    d.reorder = !d.drop && o_.reorder_prob > 0 && u(rng_) < o_.reorder_prob;
    if (o_.delay_spike_prob > 0 && u(rng_) < o_.delay_spike_prob) d.delay_ms = o_.delay_spike_ms;
    return d;
  }
  bool any() const {
    return o_.loss_prob > 0 || o_.duplicate_prob > 0 || o_.reorder_prob > 0 || o_.delay_spike_prob > 0;
  }

 private:
  TransportFaultOptions o_;
  std::mt19937_64 rng_;
};

}  // namespace biped::sim
