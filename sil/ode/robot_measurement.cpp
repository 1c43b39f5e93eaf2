#include "ode/robot_measurement.h"

#include <cmath>

#include "sensing/joint_map.h"
#include "model/actuators.h"
#include "model/robot_parameters.h"

namespace biped::sim::ode {
namespace {

Vec2<double> xz(const dVector3 v) { return Vec2<double>(v[0], v[2]); }

bool finite3(const dReal* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

Vec2<double> toePosition(const OdeRobot& robot, Leg leg) {
  const dVector3& local = robot.toeInTibia(leg);
  dVector3 w;
  dBodyGetRelPointPos(robot.tibia(leg), local[0], local[1], local[2], w);
  return xz(w);
}

Vec2<double> toeVelocity(const OdeRobot& robot, Leg leg) {
  const dVector3& local = robot.toeInTibia(leg);
  dVector3 w;
  dBodyGetRelPointVel(robot.tibia(leg), local[0], local[1], local[2], w);
  return xz(w);
}

Vec2<double> hipPosition(const OdeRobot& robot) {
  const dVector3& local = robot.hipInTorso();
  dVector3 w;
  dBodyGetRelPointPos(robot.body(Part::kTorso), local[0], local[1], local[2], w);
  return xz(w);
}

double torsoPitch(const OdeRobot& robot) {
  // Rotation about +y by phi: R = [c 0 s; 0 1 0; -s 0 c], ODE's dMatrix3 is row-major 3x4.
  const dReal* r = dBodyGetRotation(robot.body(Part::kTorso));
  return std::atan2(r[2], r[0]);
}

double torsoPitchRate(const OdeRobot& robot) { return dBodyGetAngularVel(robot.body(Part::kTorso))[1]; }

double jointAngle(const OdeRobot& robot, int physical_joint) { return dJointGetHingeAngle(robot.hinge(physical_joint)); }

double jointRate(const OdeRobot& robot, int physical_joint) {
  return dJointGetHingeAngleRate(robot.hinge(physical_joint));
}

void modelState(const OdeRobot& robot, Leg stance, Vec7<double>& q, Vec7<double>& qd) {
  for (int c = 0; c < kNumActuated; ++c) {
    const int p = physicalIndex(c, stance);
    q[c] = jointAngle(robot, p);
    qd[c] = jointRate(robot, p);
  }
  q[kTorsoPitch] = torsoPitch(robot);
  qd[kTorsoPitch] = torsoPitchRate(robot);
}

SensedState sensedState(const OdeRobot& robot, double time_s, const bool foot_contact[2]) {
  SensedState s;
  s.time_s = time_s;
  for (int p = 0; p < kNumPhysicalJoints; ++p) {
    s.joint_position[p] = jointAngle(robot, p);
    s.joint_velocity[p] = jointRate(robot, p);
  }
  s.torso_pitch = torsoPitch(robot);
  s.torso_pitch_rate = torsoPitchRate(robot);
  s.foot_contact[kLeftLeg] = foot_contact[kLeftLeg];
  s.foot_contact[kRightLeg] = foot_contact[kRightLeg];
  return s;
}

double mechanicalEnergy(const OdeRobot& robot) {
  double e = 0.0;
  for (int i = 0; i < kNumParts; ++i) {
    const dBodyID b = robot.body(static_cast<Part>(i));
    dMass m;
    dBodyGetMass(b, &m);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    const dReal* p = dBodyGetPosition(b);
    const double iyy = m.I[1 * 4 + 1];
    e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 0.5 * iyy * w[1] * w[1] +
         m.mass * params::kGravity * p[2];
  }
  // The rotors spin with their joints' relative rates (reflected inertia, model/actuators.h).
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    const double rate = jointRate(robot, j);
    e += 0.5 * actuatorOf(j).reflectedInertia() * rate * rate;
  }
  return e;
}

bool bodiesFinite(const OdeRobot& robot) {
  for (int i = 0; i < kNumParts; ++i) {
    const dBodyID b = robot.body(static_cast<Part>(i));
    const dReal* q = dBodyGetQuaternion(b);
    if (!finite3(dBodyGetPosition(b)) || !finite3(dBodyGetLinearVel(b)) || !finite3(dBodyGetAngularVel(b)) ||
        !std::isfinite(q[0]) || !finite3(q + 1))
      return false;
  }
  return true;
}

}  // namespace biped::sim::ode
