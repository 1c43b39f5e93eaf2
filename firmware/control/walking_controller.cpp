#include "control/walking_controller.h"

#include "control/phase.h"

namespace biped {

WalkingController::WalkingController(const GaitParameters* library, int count, int initial_index, Leg initial_stance,
                                     TouchdownSettings touchdown)
    : library_(library), count_(count), active_(initial_index), pending_(initial_index), tracker_(initial_stance, touchdown) {}

void WalkingController::selectForNextStep(int index) {
  if (index >= 0 && index < count_) pending_ = index;
}

WalkingController::Tick WalkingController::tick(const SensedState& sensed) {
  Tick t{};
  tracker_.toModel(sensed, t.q, t.qd);
  const double phase = normalizedPhase(library_[active_], stanceLegAngle<double>(t.q));
  t.touchdown = tracker_.detectTouchdown(sensed, t.q, phase);
  if (t.touchdown) {
    ++steps_;
    active_ = pending_;
    tracker_.toModel(sensed, t.q, t.qd);  // relabelled
  }
  t.control = hzdControl(library_[active_], t.q, t.qd);
  t.command = tracker_.toPhysical(t.control.u);
  t.active_index = active_;
  t.step = steps_;
  return t;
}

}  // namespace biped
