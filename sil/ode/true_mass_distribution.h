// The plant's true mass distribution in the firmware's link-direction form, per stance leg: the
// nominal bodies with the profile's mass, inertia and COM errors, as OdeRobot builds them. For
// tests that hold commissioning's identification against the truth; the firmware never sees it.
#pragma once

#include "model/mass_distribution.h"
#include "ode/ode_plant_options.h"
#include "ode/ode_robot.h"

namespace biped::sim {

inline MassDistribution trueMassDistribution(const PlantTruthErrors& e, Leg stance) {
  MassDistribution d = emptyMassDistribution();
  for (const BodyDescription& b : kBodies) {
    const int part = static_cast<int>(ode::partOfLink(b.link, stance));
    PointCoefficients com = b.com_from_hip;
    com.c[b.link] *= e.com_scale[part];
    addBody(d, b.link, b.mass_kg * e.mass_scale[part], com.minus(hip_relative::kStanceToe),
            b.inertia_kgm2 * e.inertia_scale[part]);
  }
  return d;
}

}  // namespace biped::sim
