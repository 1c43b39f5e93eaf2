// What can be read off the ODE bodies: points, the torso's pitch, joint angles and rates, the
// model-coordinate state for a given stance leg, the sensors, and the mechanical energy.
#pragma once

#include "sensing/sensed_state.h"
#include "model/coordinates.h"
#include "ode/ode_robot.h"

namespace biped::sim::ode {

Vec2<double> toePosition(const OdeRobot& robot, Leg leg);  // world (x, z)
Vec2<double> toeVelocity(const OdeRobot& robot, Leg leg);
Vec2<double> hipPosition(const OdeRobot& robot);

double torsoPitch(const OdeRobot& robot);      // absolute, about +y, from the torso's rotation
double torsoPitchRate(const OdeRobot& robot);  // the torso's angular velocity about +y

// Child relative to parent about +y (docs/model.md signs), physical joint order.
double jointAngle(const OdeRobot& robot, int physical_joint);
double jointRate(const OdeRobot& robot, int physical_joint);

// The pinned model's coordinates with `stance` as the stance leg (the map the firmware uses).
void modelState(const OdeRobot& robot, Leg stance, Vec7<double>& q, Vec7<double>& qd);

// Encoders, IMU pitch, contact switches (given), time.
SensedState sensedState(const OdeRobot& robot, double time_s, const bool foot_contact[2]);

// Sum over the bodies (payload included) of translational and rotational kinetic energy, the
// rotors' kinetic energy, and m g z (zero at the ground).
double mechanicalEnergy(const OdeRobot& robot);

// False if any body position, orientation or velocity is NaN or infinite.
bool bodiesFinite(const OdeRobot& robot);

}  // namespace biped::sim::ode
