// Options and constraint levels of one gait design (documented in docs/gait-design.md).
#pragma once

namespace biped::hzd {

struct DesignSettings {
  double payload_kg = 0.0;
  int degree = 5;      // Bezier degree M (at least 5)
  int intervals = 20;  // Simpson intervals along the step (2N+1 samples)
  double min_normal_force_N = 100.0;
  double max_friction_ratio = 0.6;
  double swing_clearance_m = 0.04;  // at mid-step; a 4 s (1 - s) profile elsewhere
  double min_speed_mps = 0.6;
  double max_speed_mps = 0.9;
  double max_restricted_multiplier = 0.9;
  double min_liftoff_speed_mps = 0.05;    // old stance toe's upward speed right after impact
  double min_touchdown_speed_mps = 0.05;  // swing toe's downward speed at touchdown
  double min_theta_rate = 0.2;            // rad/s, keeps the phase strictly increasing
  double torque_reference_Nm = 10.0;      // scales the cost residuals
  // Share of the reflected rotor inertia in the design's model: 1 for the robot; smaller values
  // only for the continuation that brings a rotor-free gait to the robot (hzd-design --rotor-scale).
  double rotor_scale = 1.0;
  int max_outer_iterations = 12;       // augmented Lagrangian updates
  int max_inner_iterations = 200;      // Ceres iterations per update
  double constraint_tolerance = 1e-6;  // scaled violation accepted as feasible
  // Converged: feasible and the cost per metre changed by at most this share over the last update.
  double cost_tolerance = 1e-7;
};

}  // namespace biped::hzd
