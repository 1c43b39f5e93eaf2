// One tick of the walking firmware: stance bookkeeping, the supervisor's choice of controller at
// touchdown, the active library controller's HZD law, and the supervisor's estimator update with
// the torques applied. The model terms are computed once per tick and shared.
#pragma once

#include "control/gait.h"
#include "control/hzd_control_law.h"
#include "control/stance_tracker.h"
#include "supervisor/supervisor.h"

namespace biped {

class WalkingController {
 public:
  WalkingController(const GaitParameters* library, int count, const SupervisorConfig& supervisor,
                    int initial_index, Leg initial_stance = kLeftLeg, TouchdownSettings touchdown = {});

  struct Tick {
    MotorCommand command;
    ControlOutput control;
    Vec7<double> q, qd;   // model coordinates after stance bookkeeping
    bool touchdown;       // this tick started a new step
    int active_index;     // controller used this tick
    int step;             // steps completed so far
  };

  Tick tick(const SensedState& sensed);

  // Restarts stepping and the supervisor's search (start-up, re-entry from safe mode).
  void restart(int initial_index, Leg stance);
  int active() const { return active_; }
  const Supervisor& supervisor() const { return supervisor_; }
  int stepsCompleted() const { return steps_; }
  Leg stance() const { return tracker_.stance(); }
  const GaitParameters& gait(int index) const { return library_[index]; }
  int librarySize() const { return count_; }

 private:
  const GaitParameters* library_;
  int count_;
  int active_;
  int steps_ = 0;
  bool started_ = false;
  double last_time_ = 0.0;
  StanceTracker tracker_;
  Supervisor supervisor_;
};

}  // namespace biped
