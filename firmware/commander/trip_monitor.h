// Checks each walking tick against TripLimits and says which trip (if any) fires. Also keeps the
// extremes it saw since the last arming, so a run shows how close it came to each limit.
#pragma once

#include "commander/trips.h"
#include "walking/walking_controller.h"

namespace biped {

struct TripMargins {
  double max_torso_pitch_rad = 0, min_hip_height_m = 10, max_phase = 0, max_step_time_factor = 0;
  double max_joint_excess_rad = -10;  // largest (reading - limit) over joints; negative: inside
  double max_joint_rate_rad_s = 0, max_saturated_ms = 0;
};

class TripMonitor {
 public:
  explicit TripMonitor(const TripLimits& limits) : limits_(limits) {}

  // A new stepping start (arming): step timer and saturation run restart here.
  void restart(double time_s);
  // Trips a sensed state alone shows (fall, joint range, joint rate); also used to refuse arming.
  Trip checkState(const SensedState& s, const Vec7<double>& q_model);
  // Every trip of a walking tick, in order of severity.
  Trip checkTick(const SensedState& s, const WalkingController::Tick& t, const GaitParameters& active);

  const TripMargins& margins() const { return margins_; }
  const TripLimits& limits() const { return limits_; }

 private:
  TripLimits limits_;
  TripMargins margins_;
  double step_start_s_ = 0, saturated_since_s_ = -1;
};

}  // namespace biped
