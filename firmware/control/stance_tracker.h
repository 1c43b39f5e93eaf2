// Stance bookkeeping: which physical leg is the stance leg, the maps between physical joints and
// the model's stance/swing coordinates, and touchdown detection from the state.
#pragma once

#include "io/sensed_state.h"
#include "model/coordinates.h"

namespace biped {

struct TouchdownSettings {
  double min_phase = 0.5;          // touchdown is only accepted in the second half of a step
  double height_threshold_m = 0.0;  // swing toe at or below the ground counts as touchdown
  bool use_contact_switch = true;  // a closed switch on the swing foot also counts
};

class StanceTracker {
 public:
  explicit StanceTracker(Leg stance = kLeftLeg, TouchdownSettings settings = {}) : stance_(stance), settings_(settings) {}

  Leg stance() const { return stance_; }
  void setStance(Leg l) { stance_ = l; }

  void toModel(const SensedState& s, Vec7<double>& q, Vec7<double>& qd) const;
  MotorCommand toPhysical(const Vec6<double>& u_model) const;

  // True (and the legs swap) when the swing foot has touched down.
  bool detectTouchdown(const SensedState& s, const Vec7<double>& q, double phase);

 private:
  Leg stance_;
  TouchdownSettings settings_;
};

// The physical joint of a model coordinate, for a given stance leg.
int physicalIndex(int model_coord, Leg stance);

}  // namespace biped
