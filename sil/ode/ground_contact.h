// Point contact of the two toes with the ground plane z = 0, without ODE geoms. For every world
// step the plant says which toes are in contact and this creates one ODE contact joint per such
// toe at the toe: normal +z, depth -z, Coulomb friction along x with a force bound (no friction
// row out of the plane, where nothing moves), the softness of OdePlantOptions, no bounce. A toe
// that is not in contact gets no joint, so a foot that lifts off is released without any
// bookkeeping. The forces come back through joint feedback.
//
// Friction: ODE's dContactApprox1 (bound = mu times the normal force) is not used because ODE's
// Dantzig solver takes the normal force for that bound before the friction rows have been added,
// and for a stance toe that force is well below the final one: measured at the end of a step, the
// toe slid at |f_x|/f_z = 0.34 with mu = 0.8. Instead the plant passes an explicit force bound
// (dContactApprox0, mu in newtons): mu f_z of the previous step, or unbounded for a new contact,
// and re-solves the step with mu f_z of the solution if that violates the cone (OdePlant).
//
// Position: ODE only pushes a toe that is below the plane out (ERP). A toe above the plane with a
// contact (one that landed a hair above it, or a stance toe the first-order integration of the
// rolling tibia lifts by ~1e-8 m per step) is drawn back with the same rate, through the contact's
// target normal velocity (dContactMotionN), so a loaded toe stays on the plane.
//
// Which toes are in contact (decided by OdePlant): a toe at or below the plane, or one whose joint
// carried load in the previous step. A toe that would pass through the plane during a step is
// caught by OdePlant, which splits the step at the crossing so that the impact happens at the
// plane, inside that step.
#pragma once

#include <ode/ode.h>

#include "sensing/sensed_state.h"
#include "model/coordinates.h"
#include "ode/ground_profile.h"
#include "ode/ode_robot.h"

namespace biped::sim::ode {

// The softness at the nominal step (OdePlantOptions: contact_erp, contact_cfm, dt_s).
struct ContactSurface {
  double erp = 0.0;
  double cfm = 0.0;
  double nominal_step_s = 0.0;
};

class GroundContact {
 public:
  // ground: the profile the toes stand on (default: the plane z = 0).
  explicit GroundContact(ContactSurface surface, GroundProfile ground = GroundProfile{});
  ~GroundContact();
  GroundContact(const GroundContact&) = delete;
  GroundContact& operator=(const GroundContact&) = delete;

  // Replaces the previous step's contact joints, for a world step of `step_s`: one for each toe
  // with in_contact set, friction bounded by friction_bound_N (dInfinity: sticking). ERP and CFM
  // are scaled by step_s / nominal so that a shortened step keeps the nominal ERP/h and CFM/h,
  // which is what ODE's solver sees.
  void update(const OdeRobot& robot, const bool in_contact[2], double step_s, const double friction_bound_N[2]);
  // Removes every contact joint and the remembered forces (reset).
  void clear();

  bool active(Leg leg) const { return active_[leg]; }
  // Force of the ground on the toe over the last step, N, in the ground's frame (along the ground
  // toward +x, along its normal): world (x, z) on flat ground; zero without a contact joint.
  Vec2<double> force(Leg leg) const;
  // The toe's joint pushed on it in the last step (a closed contact switch).
  bool loaded(Leg leg) const { return force(leg)[1] > 0.0; }

 private:
  ContactSurface surface_;
  GroundProfile ground_;
  Vec2<double> tangent_[2] = {Vec2<double>(1, 0), Vec2<double>(1, 0)};  // the ground's frame at each contact
  Vec2<double> normal_[2] = {Vec2<double>(0, 1), Vec2<double>(0, 1)};
  dJointGroupID group_ = nullptr;
  dJointFeedback feedback_[2] = {};
  bool active_[2] = {false, false};
};

}  // namespace biped::sim::ode
