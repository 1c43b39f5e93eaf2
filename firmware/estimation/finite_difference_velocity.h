// Joint velocities by plain finite differences of successive encoder angles over the measured
// time between them. Static memory, no filtering. The receive thread uses them only to validate
// an encoder-only state (an encoder jump gives an implausible rate and is dropped); the walking
// tick's velocities come from the state estimator (state_estimator.h).
#pragma once

#include <cstdint>

#include "sensing/sensed_state.h"

namespace biped {

class FiniteDifferenceVelocity {
 public:
  // Velocities of `position` at `utime_us` against the last committed sample (zeros before the
  // first, or when time did not advance). Does not change the class: call commit() once the
  // sample is accepted, so a rejected state never becomes the reference.
  void differentiate(const double (&position)[kNumPhysicalJoints], std::int64_t utime_us,
                     double (&velocity)[kNumPhysicalJoints]) const {
    const bool usable = have_last_ && utime_us > last_utime_us_;
    const double dt = usable ? static_cast<double>(utime_us - last_utime_us_) * 1e-6 : 0.0;
    for (int j = 0; j < kNumPhysicalJoints; ++j) velocity[j] = usable ? (position[j] - last_[j]) / dt : 0.0;
  }
  void commit(const double (&position)[kNumPhysicalJoints], std::int64_t utime_us) {
    for (int j = 0; j < kNumPhysicalJoints; ++j) last_[j] = position[j];
    last_utime_us_ = utime_us;
    have_last_ = true;
  }
  void reset() { have_last_ = false; }

 private:
  double last_[kNumPhysicalJoints] = {};
  std::int64_t last_utime_us_ = 0;
  bool have_last_ = false;
};

}  // namespace biped
