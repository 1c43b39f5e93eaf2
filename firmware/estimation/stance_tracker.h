// Stance bookkeeping: which physical leg is the stance leg, the maps between physical joints and
// the model's stance/swing coordinates, and touchdown detection from the state.
#pragma once

#include "sensing/joint_map.h"
#include "sensing/sensed_state.h"
#include "model/coordinates.h"

namespace biped {

struct TouchdownSettings {
  double min_phase = 0.5;          // touchdown is only accepted in the second half of a step
  double height_threshold_m = 0.0;  // swing toe at or below the ground counts as touchdown
  bool use_contact_switch = true;  // a closed switch on the swing foot also counts
  // With estimated sensors (noisy, offset IMU; bouncing switches) the toe height is only known to
  // a few mm: the switch must read closed this many states in a row, with the toe computed no
  // higher than switch_max_height_m; without the switch, the toe computed this far below the
  // ground (a switch that failed) is touchdown.
  int estimated_debounce_states = 1;
  double estimated_switch_max_height_m = 0.03;
  double estimated_height_threshold_m = -0.01;
  // The impact seen in the encoders: the swing toe's velocity relative to the stance toe (from the
  // joint-velocity estimate) changing this much in one tick, with the toe within
  // estimated_switch_max_height_m. The encoders show the impact a tick or two before a lagging,
  // bouncing switch closes, and until the legs swap the control law acts on the new stance leg's
  // velocities as if it still swung (the ticks that hit the torque limit). Measured on the ODE
  // walk (realistic seed 2, 250 g): a gait's own change is at most ~0.015 m/s a tick late in the
  // step; the impact's first tick through the 200 Hz filter is ~0.19 m/s (the old stance toe
  // starts to lift).
  double estimated_impact_jump_mps = 0.1;
};

class StanceTracker {
 public:
  explicit StanceTracker(Leg stance = kLeftLeg, TouchdownSettings settings = {}) : stance_(stance), settings_(settings) {}

  Leg stance() const { return stance_; }
  void setStance(Leg l) {
    stance_ = l;
    closed_states_ = 0;
  }

  void toModel(const SensedState& s, Vec7<double>& q, Vec7<double>& qd) const;
  MotorCommand toPhysical(const Vec6<double>& u_model) const;

  // True (and the legs swap) when the swing foot has touched down. estimated: the state is the
  // firmware's estimate from raw sensors (debounced switch, checked against the kinematics).
  // impact_seen: the encoders show the impact (estimated only; see estimated_impact_jump_mps).
  bool detectTouchdown(const SensedState& s, const Vec7<double>& q, double phase, bool estimated = false,
                       bool impact_seen = false);
  const TouchdownSettings& settings() const { return settings_; }

 private:
  Leg stance_;
  TouchdownSettings settings_;
  int closed_states_ = 0;  // the swing foot's switch read closed this many states in a row
};

}  // namespace biped
