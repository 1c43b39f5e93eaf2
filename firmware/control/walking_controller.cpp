#include "control/walking_controller.h"

#include <cmath>

#include "control/phase.h"

namespace biped {

WalkingController::WalkingController(const GaitParameters* library, int count, const SupervisorConfig& supervisor,
                                     int initial_index, Leg initial_stance, TouchdownSettings touchdown)
    : library_(library),
      count_(count),
      active_(initial_index),
      tracker_(initial_stance, touchdown),
      supervisor_(library, count, supervisor) {
  restart(initial_index, initial_stance);
}

void WalkingController::restart(int initial_index, Leg stance) {
  active_ = initial_index;
  tracker_.setStance(stance);
  supervisor_.reset(initial_index);
  started_ = false;
}

WalkingController::Tick WalkingController::tick(const SensedState& sensed) {
  Tick t{};
  tracker_.toModel(sensed, t.q, t.qd);
  const double phase = normalizedPhase(library_[active_], stanceLegAngle<double>(t.q));
  t.touchdown = started_ && tracker_.detectTouchdown(sensed, t.q, phase);
  if (t.touchdown) {
    ++steps_;
    tracker_.toModel(sensed, t.q, t.qd);  // relabelled
  }
  // Sensor time travels as integer microseconds (robot_state_t.utime): quantize the tick the same
  // way in-process, so `walk` and the LCM harness see identical tick lengths. A gap that is not a
  // plausible tick (negative, non-finite, a second or more) gives dt = 0: the estimators skip it
  // (found by fuzzing: huge timestamps overflowed an integer difference).
  const double gap = sensed.time_s - last_time_;
  const double dt = started_ && std::isfinite(gap) && gap > 0.0 && gap < 1.0 ? std::round(gap * 1e6) * 1e-6 : 0.0;
  if (!started_ || t.touchdown) active_ = supervisor_.onStepStart();
  started_ = true;
  last_time_ = sensed.time_s;
  const DynamicsTerms<double> terms = computeDynamicsTerms<double>(t.q, t.qd);
  t.control = hzdControl(library_[active_], t.q, t.qd, terms);
  // The estimators predict with the joint torque: the motor command less the friction it compensates.
  supervisor_.update(terms, t.qd, t.control.u - t.control.friction, dt);
  t.command = tracker_.toPhysical(t.control.u);
  t.active_index = active_;
  t.step = steps_;
  return t;
}

}  // namespace biped
