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
    case kTorso:
      return Part::kTorso;
    case kStanceFemur:
      return left ? Part::kLeftFemur : Part::kRightFemur;
    case kStanceTibia:
      return left ? Part::kLeftTibia : Part::kRightTibia;
    case kSwingFemur:
      return left ? Part::kRightFemur : Part::kLeftFemur;
    case kSwingTibia:
      return left ? Part::kRightTibia : Part::kLeftTibia;
    case kUpperArm:
      return Part::kUpperArm;
    default:
      return Part::kForearm;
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

}  // namespace

OdeRobot::OdeRobot(const PlantTruthErrors& errors) {
  for (int b = 0; b < kNumRobotBodies; ++b) com_scale_[b] = errors.com_scale[b];
  for (int leg = 0; leg < 2; ++leg) {
    femur_delta_[leg] = errors.femur_length_delta_m[leg];
    tibia_delta_[leg] = errors.tibia_length_delta_m[leg];
    if (femur_delta_[leg] != 0.0 || tibia_delta_[leg] != 0.0) kinematics_errors_ = true;
  }
  grasp_along_ = errors.grasp_along_m;
  grasp_across_ = errors.grasp_across_m;
  payload_inertia_per_kg_ = errors.payload_inertia_per_kg_m2;
  // Zero configuration, left leg stance: the true geometry relative to the true stance toe.
  auto pointFromToe = [this](const PointCoefficients& from_hip, const LinkTrig<double>& t) {
    return pointPosition<double>(fromTrueStanceToe(from_hip, kLeftLeg), t);
  };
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
    const double mass = d.mass_kg * errors.mass_scale[part], inertia = d.inertia_kgm2 * errors.inertia_scale[part];
    if (d.link == kForearm) {
      forearm_mass_ = mass;
      forearm_inertia_ = inertia;
      forearm_com_ = comFromHip(d, kLeftLeg);
    } else {
      setPointMassAndInertia(body(static_cast<Part>(part)), mass, inertia);
    }
  }
  setForearmMass();  // no payload yet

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
    const PointCoefficients c = fromTrueStanceToe(com_from_hip, stance);
    Vec2<double> p = pointPosition<double>(c, t);
    Vec2<double> v = pointVelocity<double>(c, t);  // the stance toe is at rest
    const double across = link == kForearm ? forearmComAcross(payload_kg_) : 0.0;
    if (across != 0.0) {  // off the axis: along the body's x axis (cos phi, -sin phi), and omega x r
      const double c_phi = std::cos(phi[link]), s_phi = std::sin(phi[link]), w = t.omega[link];
      p += Vec2<double>(across * c_phi, -across * s_phi);
      v += Vec2<double>(-w * across * s_phi, -w * across * c_phi);
    }
    placeBody(part, toe_x + p[0], toe_z + p[1], phi[link], v[0], v[1], t.omega[link]);
  };
  for (const BodyDescription& d : kBodies)
    put(partOfLink(d.link, stance), d.link == kForearm ? forearmWithPayloadCom(payload_kg_) : comFromHip(d, stance),
        d.link);
}

PointCoefficients OdeRobot::comFromHip(const BodyDescription& d, Leg stance) const {
  PointCoefficients c = d.com_from_hip;
  c.c[d.link] *= com_scale_[static_cast<int>(partOfLink(d.link, stance))];  // the link's own share: its COM distance
  return c;
}

PointCoefficients OdeRobot::trueGeometry(PointCoefficients c, Leg stance) const {
  if (!kinematics_errors_) return c;
  const Leg swing = otherLeg(stance);
  // A point at or beyond the knee has the femur's whole length in its femur coefficient, one at
  // the toe the tibia's whole length in its tibia coefficient (COMs keep their distances).
  auto length = [&c](LinkId link, double nominal, double delta) {
    if (c.c[link] == -nominal) c.c[link] = -(nominal + delta);
  };
  length(kStanceFemur, params::kFemurBody.length_m, femur_delta_[stance]);
  length(kSwingFemur, params::kFemurBody.length_m, femur_delta_[swing]);
  length(kStanceTibia, params::kTibiaBody.length_m, tibia_delta_[stance]);
  length(kSwingTibia, params::kTibiaBody.length_m, tibia_delta_[swing]);
  return c;
}

PointCoefficients OdeRobot::fromTrueStanceToe(const PointCoefficients& from_hip, Leg stance) const {
  if (!kinematics_errors_) return fromStanceToe(from_hip);
  return trueGeometry(from_hip, stance).minus(trueGeometry(hip_relative::kStanceToe, stance));
}

// Forearm COM and hand lie on the forearm's axis (the body's z axis): only their forearm
// coefficients differ, by the signed distance along it. The payload's own centre of mass is
// grasp_along_ further along the axis (payload-geometry; 0: at the hand) and grasp_across_ off it
// (forearmComAcross).
PointCoefficients OdeRobot::forearmWithPayloadCom(double payload_kg) const {
  const double m = forearm_mass_ + payload_kg;
  const PointCoefficients payload = hip_relative::kHand.plus(alongLink(kForearm, grasp_along_));
  return forearm_com_.scaled(forearm_mass_ / m).plus(payload.scaled(payload_kg / m));
}

double OdeRobot::forearmComAcross(double payload_kg) const {
  if (grasp_across_ == 0.0) return 0.0;
  return grasp_across_ * payload_kg / (forearm_mass_ + payload_kg);
}

void OdeRobot::setForearmMass() {
  // The forearm's inertia about its own COM plus both masses' about the common one, plus the
  // payload's own (payload-geometry; 0: a point mass).
  const double d = hip_relative::kHand.c[kForearm] + grasp_along_ - forearm_com_.c[kForearm];
  double inertia = forearm_inertia_ + forearm_mass_ * payload_kg_ / (forearm_mass_ + payload_kg_) * d * d;
  if (grasp_across_ != 0.0 || payload_inertia_per_kg_ != 0.0)
    inertia += forearm_mass_ * payload_kg_ / (forearm_mass_ + payload_kg_) * grasp_across_ * grasp_across_ +
               payload_kg_ * payload_inertia_per_kg_;
  setPointMassAndInertia(body(Part::kForearm), forearm_mass_ + payload_kg_, inertia);
}

void OdeRobot::setPayloadMass(double kg) {
  kg = std::max(kg, 0.0);
  if (kg == payload_kg_) return;
  const double shift = forearmWithPayloadCom(kg).c[kForearm] - forearmWithPayloadCom(payload_kg_).c[kForearm];
  const double shift_x = forearmComAcross(kg) - forearmComAcross(payload_kg_);  // across the axis (body x)
  dBodyID forearm = body(Part::kForearm), upper_arm = body(Part::kUpperArm);
  dJointID elbow = hinge(kElbowJoint);  // body 1 the forearm, body 2 the upper arm
  // The elbow's anchors in each body's frame, the forearm's relative to its new origin.
  dVector3 world1, world2, a1, a2, p, v;
  dJointGetHingeAnchor(elbow, world1);
  dJointGetHingeAnchor2(elbow, world2);
  dBodyGetPosRelPoint(forearm, world1[0], world1[1], world1[2], a1);
  dBodyGetPosRelPoint(upper_arm, world2[0], world2[1], world2[2], a2);
  a1[2] -= shift;
  a1[0] -= shift_x;
  dBodyGetRelPointPos(forearm, shift_x, 0, shift, p);  // the new COM, along the body's z axis (and x)
  dBodyGetRelPointVel(forearm, shift_x, 0, shift, v);
  // ODE sets a hinge's anchors from one world point and its zero angle from the bodies' present
  // orientations. Both bodies are put in the pose the hinge was made in (no rotation) with the
  // anchors at the origin, the anchors set, and the bodies put back: anchors as above, zero angle
  // as made.
  const dQuaternion identity = {1, 0, 0, 0};
  dQuaternion q1, q2;
  dBodyCopyQuaternion(forearm, q1);
  dBodyCopyQuaternion(upper_arm, q2);
  dVector3 upper_arm_position;
  dBodyCopyPosition(upper_arm, upper_arm_position);
  dBodySetQuaternion(forearm, identity);
  dBodySetQuaternion(upper_arm, identity);
  dBodySetPosition(forearm, -a1[0], -a1[1], -a1[2]);
  dBodySetPosition(upper_arm, -a2[0], -a2[1], -a2[2]);
  dJointSetHingeAnchor(elbow, 0, 0, 0);
  dBodySetQuaternion(forearm, q1);
  dBodySetQuaternion(upper_arm, q2);
  dBodySetPosition(upper_arm, upper_arm_position[0], upper_arm_position[1], upper_arm_position[2]);
  dBodySetPosition(forearm, p[0], p[1], p[2]);
  dBodySetLinearVel(forearm, v[0], v[1], v[2]);
  payload_kg_ = kg;
  setForearmMass();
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
  for (int p = 0; p < kNumPhysicalJoints; ++p) {
    s.rotor_angle[p] = rotor_angle_[p];
    s.rotor_rate[p] = rotor_rate_[p];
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
  for (int p = 0; p < kNumPhysicalJoints; ++p) {
    rotor_angle_[p] = s.rotor_angle[p];
    rotor_rate_[p] = s.rotor_rate[p];
  }
}

}  // namespace biped::sim::ode
