// Where a plant says the walk has failed: one set of limits for every plant (the ODE plant's
// OdePlantOptions and the reference plant's ReferencePlantOptions take their defaults from here).
// The firmware's own trips (firmware/commander/trips.h) are a separate, tighter set: they must fire
// while the plant still walks (test_plant_disturbances checks the order).
#pragma once

namespace biped::sim {

struct PlantFailureLimits {
  double min_hip_height_m = 0.45;    // hip above the ground
  double max_torso_pitch_rad = 1.0;  // |torso pitch|
  double max_step_duration_s = 3.0;  // a step longer than this is a stall
  double max_stance_slip_m = 0.02;   // ODE plant: horizontal drift of the stance toe from where it touched down
};

inline constexpr PlantFailureLimits kPlantFailureLimits{};

}  // namespace biped::sim
