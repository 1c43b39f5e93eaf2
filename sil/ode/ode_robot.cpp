#include "ode/ode_robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/body_points.h"
#include "model/planar_kinematics.h"
#include "ode/ode_runtime.h"

namespace biped::sim::ode {

Part partOfLink(LinkId link, Leg stance) {
  const bool left = stance == kLeftLeg;
  switch (link) {
    case kTorso: return Part::kTorso;
    case kStanceFemur: return left ? Part::kLeftFemur : Part::kRightFemur;
    case kStanceTibia: return left ? Part::kLeftTibia : Part::kRightTibia;
    case kSwingFemur: return left ? Part::kRightFemur : Part::kLeftFemur;
    case kSwingTibia: return left ? Part::kRightTibia : Part::kLeftTibia;
    case kUpperArm: return Part::kUpperArm;
    default: return Part::kForearm;
  }
}

namespace {

// A point mass plus an isotropic inertia about the body origin (the centre of mass). Only the
// y entry matters (motion is planar); isotropy also makes ODE's gyroscopic term vanish exactly.
void setPointMassAndInertia(dBodyID body, double mass, double inertia) {
  dMass m;
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(body, &m);
}

Vec2<double> pointFromToe(const PointCoefficients& from_hip, const LinkTrig<double>& t) {
  return pointPosition<double>(fromStanceToe(from_hip), t);
}

}  // namespace

OdeRobot::OdeRobot(const PlantTruthErrors& errors) {
  for (int b = 0; b < kNumRobotBodies; ++b) com_scale_[b] = errors.com_scale[b];
  ensureOdeInitialized();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  if (threading_ == nullptr) throw std::runtime_error("dThreadingAllocateSelfThreadedImplementation failed");
  world_ = dWorldCreate();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0, 0, -params::kGravity);
  // Joint constraint stabilization: ODE's double-precision defaults (ERP 0.2, CFM 1e-10).

  for (auto& b : bodies_) b = dBodyCreate(world_);
  for (const BodyDescription& d : kBodies) {
    const int part = static_cast<int>(partOfLink(d.link, kLeftLeg));
    const double table_inertia = d.inertia_kgm2 * errors.inertia_scale[part];
    const double inertia = d.link == kForearm ? table_inertia - kPayloadBodyInertia_kgm2 : table_inertia;
    setPointMassAndInertia(body(static_cast<Part>(part)), d.mass_kg * errors.mass_scale[part], inertia);
  }
  setPayloadMass(0.0);

  // Joints are created in the zero configuration (standing straight, left toe at the origin), so
  // ODE's zero hinge angles are the model's zero angles.
  const Vec7<double> zero = Vec7<double>::Zero();
  place(zero, zero, kLeftLeg, 0.0, 0.0);
  const LinkTrig<double> t(zero, zero);
  struct HingeSpec {
    PhysicalJoint joint;
    Part child, parent;
    PointCoefficients anchor_from_hip;  // left leg = stance in the zero configuration
  };
  const HingeSpec specs[kNumPhysicalJoints] = {
      {kLeftHipJoint, Part::kLeftFemur, Part::kTorso, hip_relative::kHip},
      {kLeftKneeJoint, Part::kLeftTibia, Part::kLeftFemur, hip_relative::kStanceKneeJoint},
      {kRightHipJoint, Part::kRightFemur, Part::kTorso, hip_relative::kHip},
      {kRightKneeJoint, Part::kRightTibia, Part::kRightFemur, hip_relative::kSwingKneeJoint},
      {kShoulderJoint, Part::kUpperArm, Part::kTorso, hip_relative::kShoulderJoint},
      {kElbowJoint, Part::kForearm, Part::kUpperArm, hip_relative::kElbowJoint},
  };
  for (const HingeSpec& s : specs) {
    dJointID j = dJointCreateHinge(world_, nullptr);
    dJointAttach(j, body(s.child), body(s.parent));
    const Vec2<double> a = pointFromToe(s.anchor_from_hip, t);
    dJointSetHingeAnchor(j, a[0], 0, a[1]);
    dJointSetHingeAxis(j, 0, 1, 0);
    hinges_[s.joint] = j;
  }
  hand_ = dJointCreateFixed(world_, nullptr);
  dJointAttach(hand_, body(Part::kForearm), body(Part::kPayload));
  dJointSetFixed(hand_);

  const Vec2<double> left_toe = pointFromToe(hip_relative::kStanceToe, t);
  const Vec2<double> right_toe = pointFromToe(hip_relative::kSwingToe, t);
  const Vec2<double> hip = pointFromToe(hip_relative::kHip, t);
  dBodyGetPosRelPoint(body(Part::kLeftTibia), left_toe[0], 0, left_toe[1], toe_local_[kLeftLeg]);
  dBodyGetPosRelPoint(body(Part::kRightTibia), right_toe[0], 0, right_toe[1], toe_local_[kRightLeg]);
  dBodyGetPosRelPoint(body(Part::kTorso), hip[0], 0, hip[1], hip_local_);
}

OdeRobot::~OdeRobot() {
  if (world_) dWorldDestroy(world_);  // destroys the bodies and the (non-group) joints
  if (threading_) {
    dThreadingImplementationShutdownProcessing(threading_);
    dThreadingFreeImplementation(threading_);
  }
}

void OdeRobot::placeBody(Part part, double x, double z, double phi, double vx, double vz, double omega) {
  dBodyID b = body(part);
  dBodySetPosition(b, x, 0, z);
  const dQuaternion q = {std::cos(0.5 * phi), 0, std::sin(0.5 * phi), 0};  // (w, x, y, z): about +y
  dBodySetQuaternion(b, q);
  dBodySetLinearVel(b, vx, 0, vz);
  dBodySetAngularVel(b, 0, omega, 0);
  dBodySetForce(b, 0, 0, 0);
  dBodySetTorque(b, 0, 0, 0);
}

void OdeRobot::place(const Vec7<double>& q, const Vec7<double>& qd, Leg stance, double toe_x, double toe_z) {
  const LinkTrig<double> t(q, qd);
  const Vec7<double> phi = linkAngles<double>(q);
  auto put = [&](Part part, const PointCoefficients& com_from_hip, LinkId link) {
    const PointCoefficients c = fromStanceToe(com_from_hip);
    const Vec2<double> p = pointPosition<double>(c, t);
    const Vec2<double> v = pointVelocity<double>(c, t);  // the stance toe is at rest
    placeBody(part, toe_x + p[0], toe_z + p[1], phi[link], v[0], v[1], t.omega[link]);
  };
  for (const BodyDescription& d : kBodies) put(partOfLink(d.link, stance), comFromHip(d, stance), d.link);
  put(Part::kPayload, hip_relative::kHand, kForearm);  // rigidly carried by the forearm
}

PointCoefficients OdeRobot::comFromHip(const BodyDescription& d, Leg stance) const {
  PointCoefficients c = d.com_from_hip;
  c.c[d.link] *= com_scale_[static_cast<int>(partOfLink(d.link, stance))];  // the link's own share: its COM distance
  return c;
}

void OdeRobot::setPayloadMass(double kg) {
  setPointMassAndInertia(body(Part::kPayload), std::max(kg, kMinPayloadBodyMass_kg), kPayloadBodyInertia_kgm2);
}

double OdeRobot::payloadBodyMass() const {
  dMass m;
  dBodyGetMass(body(Part::kPayload), &m);
  return m.mass;
}

void OdeRobot::projectToPlane() {
  for (dBodyID b : bodies_) {
    const dReal* p = dBodyGetPosition(b);
    dBodySetPosition(b, p[0], 0, p[2]);
    const dReal* q = dBodyGetQuaternion(b);
    const double half = std::atan2(q[2], q[0]);  // half the rotation about +y
    const dQuaternion planar = {std::cos(half), 0, std::sin(half), 0};
    dBodySetQuaternion(b, planar);
    const dReal* v = dBodyGetLinearVel(b);
    dBodySetLinearVel(b, v[0], 0, v[2]);
    const dReal* w = dBodyGetAngularVel(b);
    dBodySetAngularVel(b, 0, w[1], 0);
  }
}

void OdeRobot::save(Snapshot& s) const {
  for (int i = 0; i < kNumParts; ++i) {
    const dBodyID b = bodies_[i];
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int k = 0; k < 3; ++k) {
      s.position[i][k] = p[k];
      s.linear_velocity[i][k] = v[k];
      s.angular_velocity[i][k] = w[k];
    }
    for (int k = 0; k < 4; ++k) s.quaternion[i][k] = q[k];
  }
}

void OdeRobot::restore(const Snapshot& s) {
  for (int i = 0; i < kNumParts; ++i) {
    const dBodyID b = bodies_[i];
    dBodySetPosition(b, s.position[i][0], s.position[i][1], s.position[i][2]);
    const dQuaternion q = {s.quaternion[i][0], s.quaternion[i][1], s.quaternion[i][2], s.quaternion[i][3]};
    dBodySetQuaternion(b, q);
    dBodySetLinearVel(b, s.linear_velocity[i][0], s.linear_velocity[i][1], s.linear_velocity[i][2]);
    dBodySetAngularVel(b, s.angular_velocity[i][0], s.angular_velocity[i][1], s.angular_velocity[i][2]);
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
  }
}

}  // namespace biped::sim::ode
