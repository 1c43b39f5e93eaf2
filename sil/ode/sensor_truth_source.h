// The sensor models' truth read off the ODE plant: the exact sensors of sense() plus the world
// velocity of the IMU point. The IMU sits on the torso at the hip axis (a project choice: a
// pelvis-mounted IMU, as on Cassie), a point the body errors of a profile do not move.
#pragma once

#include "ode/ode_plant.h"
#include "sensors/sensor_truth.h"

namespace biped::sim {

SensorTruth sensorTruth(const OdePlant& plant);

}  // namespace biped::sim
