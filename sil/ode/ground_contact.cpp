#include "ode/ground_contact.h"

#include "ode/robot_measurement.h"

namespace biped::sim::ode {

GroundContact::GroundContact(ContactSurface surface, GroundProfile ground)
    : surface_(surface), ground_(ground), group_(dJointGroupCreate(0)) {}

GroundContact::~GroundContact() {
  if (group_) dJointGroupDestroy(group_);
}

void GroundContact::clear() {
  dJointGroupEmpty(group_);
  for (Leg leg : {kLeftLeg, kRightLeg}) {
    active_[leg] = false;
    feedback_[leg] = dJointFeedback{};
  }
}

void GroundContact::update(const OdeRobot& robot, const bool in_contact[2], double step_s,
                           const double friction_bound_N[2]) {
  dJointGroupEmpty(group_);
  const double scale = step_s / surface_.nominal_step_s;
  for (Leg leg : {kLeftLeg, kRightLeg}) {
    active_[leg] = in_contact[leg];
    feedback_[leg] = dJointFeedback{};
    if (!in_contact[leg]) continue;
    const Vec2<double> toe = toePosition(robot, leg);
    dContact c{};
    // One friction row, along x: the motion is in the x-z plane, so the out-of-plane row's force
    // is zero but for round-off (projectToPlane removes that drift anyway), and one row fewer in
    // every solve. dContactMu2 with mu2 = 0 is ODE's way of dropping the second direction.
    c.surface.mode = dContactApprox0 | dContactSoftERP | dContactSoftCFM | dContactFDir1 | dContactMu2;
    c.surface.mu = friction_bound_N[leg];  // N
    c.surface.mu2 = 0.0;
    c.fdir1[0] = 1.0;
    c.surface.soft_erp = surface_.erp * scale;
    c.surface.soft_cfm = surface_.cfm * scale;
    c.surface.bounce = 0.0;
    c.geom.pos[0] = toe[0];
    c.geom.pos[1] = 0.0;
    c.geom.pos[2] = toe[1];
    c.geom.normal[0] = 0.0;
    c.geom.normal[1] = 0.0;
    c.geom.normal[2] = 1.0;  // into body 1 (the tibia), out of the ground
    // On a slope or a step's ramp: the ground's normal and tangent at the toe, the height along
    // the normal (the plane's own numbers when flat, the branch below exactly as before).
    const double height = ground_.flat() ? toe[1] : ground_.clearance(toe);
    if (!ground_.flat()) {
      tangent_[leg] = ground_.tangent(toe[0]);
      normal_[leg] = ground_.normal(toe[0]);
      c.fdir1[0] = tangent_[leg][0];
      c.fdir1[2] = tangent_[leg][1];
      c.geom.normal[0] = normal_[leg][0];
      c.geom.normal[2] = normal_[leg][1];
    }
    if (height <= 0.0) {
      c.geom.depth = -height;  // pushed out at ERP/h times the depth
    } else {
      c.geom.depth = 0.0;  // drawn back at the same rate: a target normal velocity toward the plane
      c.surface.mode |= dContactMotionN;
      c.surface.motionN = -surface_.erp / surface_.nominal_step_s * height;
    }
    dJointID j = dJointCreateContact(robot.world(), group_, &c);
    dJointAttach(j, robot.tibia(leg), nullptr);
    dJointSetFeedback(j, &feedback_[leg]);
  }
}

Vec2<double> GroundContact::force(Leg leg) const {
  if (!active_[leg]) return Vec2<double>::Zero();
  Vec2<double> f(feedback_[leg].f1[0], feedback_[leg].f1[2]);
  if (ground_.flat()) return f;
  return Vec2<double>(f.dot(tangent_[leg]), f.dot(normal_[leg]));
}

}  // namespace biped::sim::ode
