// Disturbances of the ODE plant for fault campaigns (PlantDisturbances in ode_plant_options.h):
// a horizontal force on the torso's centre of mass for a while (a push), and a stretch of
// ground that is not there (a hole: a toe above it finds no plane to land on and falls into a pit
// without walls or bottom; the robot falls or its firmware trips).
#pragma once

#include "model/coordinates.h"
#include "ode/ode_plant_options.h"
#include "ode/ode_robot.h"

namespace biped::sim::ode {

// Adds the push to the torso for a world step starting at time t_s (ODE clears the forces after
// every step, so this is called before each one).
void applyPush(const OdeRobot& robot, const PlantDisturbances& d, double t_s);

// A toe deeper than this below the plane is in the hole's pit (touchdowns land within ~1e-9 m).
inline constexpr double kPitWallDepth_m = 0.01;

// Is there ground under world x?
bool groundUnder(const PlantDisturbances& d, double x_m);

// A toe at or below the plane z = 0 where there is ground (and not down in the pit).
bool onOrBelowGround(const PlantDisturbances& d, const Vec2<double>& toe);

}  // namespace biped::sim::ode
