// The robot as ODE rigid bodies: torso, two femurs, two tibias, upper arm and forearm, the payload
// (a point mass at the hand) part of the forearm body, with hinges about +y at hips, knees,
// shoulder and elbow.
// Every number comes from firmware/model/robot_parameters.h through the model's point tables.
//
// World frame: x forward, z up, y into the page; every body rotates about +y only, and a
// positive angle tilts the body's z axis toward +x, exactly the model's link angle. Each body's
// origin is its centre of mass and its z axis is the link's upward direction u(phi).
#pragma once

#include <ode/ode.h>
#include <ode/threading_impl.h>

#include <array>

#include "sensing/sensed_state.h"
#include "model/body_points.h"
#include "model/coordinates.h"
#include "ode/ode_plant_options.h"

namespace biped::sim::ode {

// The physical bodies (not stance/swing roles).
// The forearm body carries the payload: its mass, centre of mass and inertia are the forearm's and
// the payload's together (a body of its own, held by a fixed joint, cost six constraint rows in
// every solve).
enum class Part : int { kTorso, kLeftFemur, kLeftTibia, kRightFemur, kRightTibia, kUpperArm, kForearm };
inline constexpr int kNumParts = 7;

// The body carrying model link `link` while `stance` is the stance leg.
Part partOfLink(LinkId link, Leg stance);

class OdeRobot {
 public:
  // The bodies of the parameter table, each body's mass, inertia and COM distance scaled by the
  // plant's truth errors (all 1: the table).
  explicit OdeRobot(const PlantTruthErrors& errors = PlantTruthErrors{});
  ~OdeRobot();
  OdeRobot(const OdeRobot&) = delete;
  OdeRobot& operator=(const OdeRobot&) = delete;

  dWorldID world() const { return world_; }
  dBodyID body(Part p) const { return bodies_[static_cast<int>(p)]; }
  // Hinge of a physical joint (io/sensed_state.h order). Body 1 is the child, body 2 the parent,
  // so ODE's hinge angle is the child's rotation relative to the parent about +y (the model's
  // joint angle) and dJointAddHingeTorque(+u) puts +u on the child and -u on the parent.
  dJointID hinge(int physical_joint) const { return hinges_[physical_joint]; }

  // Places every body from model coordinates: the stance toe at (toe_x, toe_z), at rest there,
  // links and velocities from the pinned model's kinematics.
  void place(const Vec7<double>& q, const Vec7<double>& qd, Leg stance, double toe_x, double toe_z);

  // The payload at the hand: the forearm body's mass, inertia and centre of mass become the
  // forearm's and the payload's together. The body's origin (its centre of mass) moves along the
  // forearm, the motion of the rigid forearm unchanged, and the elbow keeps its anchors.
  void setPayloadMass(double kg);
  double payloadBodyMass() const { return payload_kg_; }
  bool kinematicsErrors() const { return kinematics_errors_; }  // true link lengths differ from the table

  // Removes the out-of-plane round-off ODE accumulates (y position and velocity, angular velocity
  // about x and z, rotation other than about y); see the README for why Plane2D is not used.
  void projectToPlane();

  // Every body's position, orientation and velocities, to redo part of a substep.
  struct Snapshot {
    double position[kNumParts][3];
    double quaternion[kNumParts][4];
    double linear_velocity[kNumParts][3];
    double angular_velocity[kNumParts][3];
    double rotor_angle[kNumPhysicalJoints];  // compliant gears' rotors (actuator-dynamics)
    double rotor_rate[kNumPhysicalJoints];
  };
  void save(Snapshot& s) const;
  void restore(const Snapshot& s);

  // The rotor of a joint whose gear is compliant (actuator-dynamics; OdePlant integrates it), in
  // joint-side angle and rate. Unused with rigid gears.
  double rotorAngle(int p) const { return rotor_angle_[p]; }
  double rotorRate(int p) const { return rotor_rate_[p]; }
  void setRotor(int p, double angle, double rate) {
    rotor_angle_[p] = angle;
    rotor_rate_[p] = rate;
  }

  // Toe of a leg in its tibia's frame; hip in the torso's frame.
  const dVector3& toeInTibia(Leg leg) const { return toe_local_[leg]; }
  const dVector3& hipInTorso() const { return hip_local_; }
  dBodyID tibia(Leg leg) const { return body(leg == kLeftLeg ? Part::kLeftTibia : Part::kRightTibia); }

 private:
  void placeBody(Part part, double x, double z, double phi, double vx, double vz, double omega);
  // Where a body's centre of mass is (from the hip), with its COM error; the forearm's with the payload.
  PointCoefficients comFromHip(const BodyDescription& d, Leg stance) const;
  PointCoefficients forearmWithPayloadCom(double payload_kg) const;
  // The forearm body's centre of mass across the forearm's axis (body x), m: the payload's grasp
  // offset across, weighted by its share of the body's mass.
  double forearmComAcross(double payload_kg) const;
  void setForearmMass();
  // A point's coefficients with the true femur and tibia lengths (kinematics errors; the point
  // beyond a knee or at a toe moves by the length errors of the links between), and relative to
  // the true stance toe.
  PointCoefficients trueGeometry(PointCoefficients c, Leg stance) const;
  PointCoefficients fromTrueStanceToe(const PointCoefficients& from_hip, Leg stance) const;

  std::array<double, kNumRobotBodies> com_scale_{};
  double femur_delta_[2] = {0, 0}, tibia_delta_[2] = {0, 0};  // physical legs
  bool kinematics_errors_ = false;
  double grasp_along_ = 0.0, grasp_across_ = 0.0, payload_inertia_per_kg_ = 0.0;

  // Each world has its own (single-threaded) threading implementation: a world without one shares
  // ODE's process-wide built-in implementation, whose job list is not thread-safe, so two threads
  // stepping their own worlds at once corrupted it (ODE's threading_impl.h says so).
  dThreadingImplementationID threading_ = nullptr;
  dWorldID world_ = nullptr;
  std::array<dBodyID, kNumParts> bodies_{};
  std::array<dJointID, kNumPhysicalJoints> hinges_{};
  double forearm_mass_ = 0.0, forearm_inertia_ = 0.0;  // the forearm's own (with truth errors)
  PointCoefficients forearm_com_{};                      // the forearm's own COM, from the hip
  double payload_kg_ = 0.0;
  double rotor_angle_[kNumPhysicalJoints] = {}, rotor_rate_[kNumPhysicalJoints] = {};
  dVector3 toe_local_[2] = {};
  dVector3 hip_local_ = {};
};

}  // namespace biped::sim::ode
