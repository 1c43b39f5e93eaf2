// Point contact of the two toes with the ground plane z = 0, without ODE geoms. For every world
// step the plant says which toes are in contact and this creates one ODE contact joint per such
// toe at the toe (normal +z, depth -z, Coulomb friction in ODE's pyramid approximation
// dContactApprox1, the softness of OdePlantOptions, no bounce). A toe that is not in contact gets
// no joint, so a foot that lifts off is released without any bookkeeping. The forces come back
// through joint feedback.
//
// Which toes are in contact (decided by OdePlant): a toe at or below the plane, or one whose joint
// carried load in the previous step (a toe that landed a hair above the plane). A toe that would
// pass through the plane during a step is caught by OdePlant, which splits the step at the
// crossing so that the impact happens at the plane, inside that step.
#pragma once

#include <ode/ode.h>

#include "io/sensed_state.h"
#include "model/coordinates.h"
#include "ode/ode_robot.h"

namespace biped::sim::ode {

struct ContactSurface {
  double mu = 0.8;
  double erp = 0.2;
  double cfm = 1e-8;
};

class GroundContact {
 public:
  explicit GroundContact(ContactSurface surface);
  ~GroundContact();
  GroundContact(const GroundContact&) = delete;
  GroundContact& operator=(const GroundContact&) = delete;

  // Replaces the previous step's contact joints: one for each toe with in_contact set.
  // `scale` (step length / nominal step) multiplies ERP and CFM so that a shortened step has the
  // nominal step's ERP/h and CFM/h, which is what ODE's solver sees.
  void update(const OdeRobot& robot, const bool in_contact[2], double scale);
  // Removes every contact joint and the remembered forces (reset).
  void clear();

  bool active(Leg leg) const { return active_[leg]; }
  // Force of the ground on the toe (x, z) over the last step, N; zero without a contact joint.
  Vec2<double> force(Leg leg) const;
  // The toe's joint pushed on it in the last step (a closed contact switch).
  bool loaded(Leg leg) const { return force(leg)[1] > 0.0; }

 private:
  ContactSurface surface_;
  dJointGroupID group_ = nullptr;
  dJointFeedback feedback_[2] = {};
  bool active_[2] = {false, false};
};

}  // namespace biped::sim::ode
