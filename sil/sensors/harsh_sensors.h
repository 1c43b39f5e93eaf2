// The harsh profile's sensor errors outside the datasheet's form (sil/ode/README.md, "Robot
// profiles"): touchdown vibration of the IMU, a contact switch with a force threshold, lag and
// missed touchdowns. Each with its own random stream; with zero settings each is the identity.
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <utility>

namespace biped::sim {

// A decaying oscillation started at every touchdown: amplitude x U[0.5, 1] (drawn per touchdown)
// x exp(-t / decay) x sin(2 pi f t) on the gyro, the same envelope with its own phase on the
// accelerometer's x and z.
class ImpactVibration {
 public:
  ImpactVibration(double gyro_amp, double accel_amp, double hz, double decay_s, std::uint64_t seed)
      : gyro_amp_(gyro_amp), accel_amp_(accel_amp), hz_(hz), decay_s_(decay_s), rng_(seed) {}
  bool on() const { return (gyro_amp_ > 0 || accel_amp_ > 0) && hz_ > 0 && decay_s_ > 0; }
  void touchdown(double time_s) {
    start_s_ = time_s;
    scale_ = std::uniform_real_distribution<double>(0.5, 1.0)(rng_);
    phase_ = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng_);
  }
  // Gyro (rad/s) and accelerometer (x, z; m/s^2) terms at time_s.
  void at(double time_s, double& gyro, double (&accel)[2]) const {
    gyro = accel[0] = accel[1] = 0.0;
    if (start_s_ < 0.0 || time_s < start_s_) return;
    const double t = time_s - start_s_, envelope = scale_ * std::exp(-t / decay_s_), w = 2.0 * M_PI * hz_ * t;
    gyro = gyro_amp_ * envelope * std::sin(w);
    accel[0] = accel_amp_ * envelope * std::sin(w + phase_);
    accel[1] = accel_amp_ * envelope * std::cos(w + phase_);
  }

 private:
  double gyro_amp_, accel_amp_, hz_, decay_s_;
  double start_s_ = -1.0, scale_ = 0.0, phase_ = 0.0;
  std::mt19937_64 rng_;
};

// A contact switch in front of the bouncing one: closed when the normal force exceeds the
// threshold, read lag_s late (the force's state at the newest sample at least lag_s old), and with
// probability miss_prob at each closing a missed touchdown: it stays open until the force opens.
// A missed touchdown is an impact's bounce: a foot on the ground at power-on (the first reading)
// has had no impact, and its switch reads the load once the force passes the threshold, until the
// foot first leaves the ground. (Before, a miss drawn there left the robot
// with both switches open from power-on, a robot the firmware rightly refuses to arm, while the
// SIL's start, a step already in motion, fell under the safe damping: harsh seeds 9948, 11330,
// 13110, 13408.) The draw is made all the same, so every later closing draws what it drew before.
class ThresholdContact {
 public:
  ThresholdContact(double threshold_N, double lag_s, double miss_prob, std::uint64_t seed)
      : threshold_(threshold_N), lag_(lag_s), miss_(miss_prob), rng_(seed) {}
  bool read(bool exact_contact, double force_N, double time_s) {
    // With no threshold the exact contact (on the ground or loaded) is the raw state.
    bool raw = threshold_ > 0.0 ? force_N > threshold_ : exact_contact;
    if (raw && !last_raw_ && miss_ > 0.0) missed_ = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < miss_;
    if (!powered_) on_ground_since_power_on_ = exact_contact;
    powered_ = true;
    if (!exact_contact) on_ground_since_power_on_ = false;
    if (!raw || on_ground_since_power_on_) missed_ = false;
    last_raw_ = raw;
    raw = raw && !missed_;
    if (!(lag_ > 0.0)) return raw;
    history_.emplace_back(time_s, raw);
    // The newest sample at least lag_s old (tolerance 1e-9 s); before there is one, the oldest.
    bool out = history_.front().second;
    while (history_.size() > 1 && history_[1].first <= time_s - lag_ + 1e-9) history_.pop_front();
    if (history_.front().first <= time_s - lag_ + 1e-9) out = history_.front().second;
    return out;
  }

 private:
  double threshold_, lag_, miss_;
  bool last_raw_ = false, missed_ = false, powered_ = false, on_ground_since_power_on_ = false;
  std::deque<std::pair<double, bool>> history_;
  std::mt19937_64 rng_;
};

}  // namespace biped::sim
