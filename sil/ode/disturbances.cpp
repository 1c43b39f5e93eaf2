#include "ode/disturbances.h"

namespace biped::sim::ode {

void applyPush(const OdeRobot& robot, const PlantDisturbances& d, double t_s) {
  if (d.push_start_s < 0.0 || t_s < d.push_start_s || t_s >= d.push_start_s + d.push_duration_s) return;
  dBodyAddForce(robot.body(Part::kTorso), d.push_force_N, 0.0, 0.0);
}

bool groundUnder(const PlantDisturbances& d, double x_m) {
  return !(d.hole_width_m > 0.0 && x_m >= d.hole_start_m && x_m < d.hole_start_m + d.hole_width_m);
}

bool onOrBelowGround(const PlantDisturbances& d, const Vec2<double>& toe) {
  if (toe[1] > 0.0 || !groundUnder(d, toe[0])) return false;
  // A toe this far below the plane only got there through the hole: it is in the pit, whose walls
  // are not modelled (it finds no ground under the plane either side of the hole).
  return d.hole_width_m <= 0.0 || toe[1] >= -kPitWallDepth_m;
}

}  // namespace biped::sim::ode
