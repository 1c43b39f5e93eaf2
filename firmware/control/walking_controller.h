// The low-level walking loop of one tick: stance bookkeeping, the active library controller's
// HZD law, and the switch to the controller chosen for the next step (applied at touchdown).
#pragma once

#include "control/gait.h"
#include "control/hzd_control_law.h"
#include "control/stance_tracker.h"

namespace biped {

class WalkingController {
 public:
  WalkingController(const GaitParameters* library, int count, int initial_index, Leg initial_stance = kLeftLeg,
                    TouchdownSettings touchdown = {});

  struct Tick {
    MotorCommand command;
    ControlOutput control;
    Vec7<double> q, qd;   // model coordinates after stance bookkeeping
    bool touchdown;       // this tick started a new step
    int active_index;     // controller used this tick
    int step;             // steps completed so far
  };

  Tick tick(const SensedState& sensed);

  // The controller for the next step (from the supervisor); applied at the next touchdown.
  void selectForNextStep(int index);
  int active() const { return active_; }
  int pending() const { return pending_; }
  int stepsCompleted() const { return steps_; }
  Leg stance() const { return tracker_.stance(); }
  const GaitParameters& gait(int index) const { return library_[index]; }
  int librarySize() const { return count_; }

 private:
  const GaitParameters* library_;
  int count_;
  int active_;
  int pending_;
  int steps_ = 0;
  StanceTracker tracker_;
};

}  // namespace biped
