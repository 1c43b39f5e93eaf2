// Options of the ODE software-in-the-loop plant (sil/ode/README.md explains the choices).
#pragma once

#include <functional>

#include "failure_limits.h"
#include "sensing/sensed_state.h"

namespace biped::sim {

// The robot as it is: what differs from the firmware's canonical model (the parameter table with
// its actuators) and the firmware cannot know. All 1: the plant is the canonical model. Filled by
// the robot profiles (--robot, sil/ode/README.md); indices are physical joints and ODE bodies.
inline constexpr int kNumRobotBodies = 7;  // torso, left femur, left tibia, right femur, right tibia, upper arm, forearm
struct PlantTruthErrors {
  double friction_scale[kNumPhysicalJoints] = {1, 1, 1, 1, 1, 1};         // true / nominal friction (Coulomb and viscous)
  double torque_constant_scale[kNumPhysicalJoints] = {1, 1, 1, 1, 1, 1};  // delivered / commanded torque
  double mass_scale[kNumRobotBodies] = {1, 1, 1, 1, 1, 1, 1};
  double inertia_scale[kNumRobotBodies] = {1, 1, 1, 1, 1, 1, 1};     // about the body's own COM
  double com_scale[kNumRobotBodies] = {1, 1, 1, 1, 1, 1, 1};         // COM distance from the proximal joint

  // The harsh profile's plant errors (sil/ode/README.md, "Robot profiles"), outside the forms the
  // firmware's model has. All zero: off, and the plant is exactly the one without them.
  // kinematics: femur and tibia lengths of each leg differ from the table by this (m; left, right).
  double femur_length_delta_m[2] = {0, 0};
  double tibia_length_delta_m[2] = {0, 0};
  // payload-geometry: the payload's centre of mass is off the model's hand point along the forearm
  // (positive toward the elbow: the link's direction u) and across it (the forearm body's x, m), and it is a body with its own inertia about
  // its centre of mass (kg m^2 per kg of payload: a box of sides a, b gives (a^2 + b^2) / 12).
  double grasp_along_m = 0.0;
  double grasp_across_m = 0.0;
  double payload_inertia_per_kg_m2 = 0.0;
  // actuator-dynamics, per physical joint: friction with stiction (break-away = ratio x Coulomb,
  // falling to Coulomb over the Stribeck velocity) instead of the fit's tanh; backlash at the output
  // (rad, the whole dead band) with a torsional gear spring-damper between rotor and link; the
  // motor's torque limited linearly to zero at the no-load speed (joint side, rad/s).
  double breakaway_ratio[kNumPhysicalJoints] = {0, 0, 0, 0, 0, 0};   // 0: the fit's friction form
  double stribeck_velocity_radps[kNumPhysicalJoints] = {0, 0, 0, 0, 0, 0};
  double backlash_rad[kNumPhysicalJoints] = {0, 0, 0, 0, 0, 0};
  double gear_stiffness_Nm_per_rad[kNumPhysicalJoints] = {0, 0, 0, 0, 0, 0};  // 0: rigid gear (no backlash either)
  double gear_damping_Nms[kNumPhysicalJoints] = {0, 0, 0, 0, 0, 0};
  double no_load_speed_radps[kNumPhysicalJoints] = {0, 0, 0, 0, 0, 0};  // 0: no torque-speed limit
  // The ground (not the robot, but as unknown to the firmware): a plane rising by tan(slope) per
  // metre of +x, plus height steps (ramps of step_ramp_m) every step_every_m of x, each segment's
  // height the one before plus or minus step_height_m (segment_height_m[i] for x in segment i).
  double slope_rad = 0.0;
  double step_every_m = 0.0;  // 0: no steps
  double step_ramp_m = 0.02;
  static constexpr int kMaxGroundSegments = 64;
  double segment_height_m[kMaxGroundSegments] = {};
  // soft-ground: the contact as a spring-damper of this stiffness and damping instead of the rigid
  // default (0: off; OdePlant turns them into ERP and CFM at its step).
  double soft_ground_stiffness_N_per_m = 0.0;
  double soft_ground_damping_Ns_per_m = 0.0;
};

// Disturbances a fault campaign puts on the robot (sil/ode/disturbances.h): a horizontal push on
// the torso and a hole in the ground. The defaults put none.
struct PlantDisturbances {
  double push_start_s = -1.0;    // simulated time the push starts; < 0: no push
  double push_duration_s = 0.0;  // how long it lasts
  double push_force_N = 0.0;     // along world +x (forward); negative pushes backward
  double hole_start_m = 0.0;     // the ground is absent for world x in [start, start + width)
  double hole_width_m = 0.0;     // 0: no hole
};

struct OdePlantOptions {
  // Integration step of dWorldStep / dWorldQuickStep. 0.25 ms: four substeps per 1 kHz control
  // tick (the reference plant's campaign step). Against the reference plant the steady step moves
  // by 0.14 % in energy, 0.02 % in length and 0.13 % in duration from 0.1 ms (to -0.23 %, -0.04 %
  // and +0.21 %, within test_ode_agreement's bounds) for 2.4x less CPU: sil/ode/README.md.
  double dt_s = 2.5e-4;

  // Coulomb friction of the toe contacts (ODE's pyramid approximation, dContactApprox1:
  // |f_t| <= mu f_n per friction direction, f_n from the same solve).
  double friction_mu = 0.8;

  // Contact softness (ODE soft_erp / soft_cfm). As a spring-damper, k = ERP / (h CFM) and
  // c = (1 - ERP) / CFM: with h = 2.5e-4 s these give k = 8e10 N/m and c = 8e7 N s/m, a damping
  // ratio of about 24 for the whole robot on one toe. Effectively rigid and fully inelastic: the
  // static penetration under the robot's weight is ~4e-9 m, the normal velocity is stopped within
  // the step of touchdown, no bounce (dContactBounce is never set).
  double contact_erp = 0.2;
  double contact_cfm = 1e-8;
  // ODE's contact surface layer (penetration that is not pushed out). Touchdowns are located at the
  // plane (the step is split at the crossing), so none is needed.
  double contact_surface_layer_m = 0.0;
  // Stabilization of the hinge and fixed joints (ODE's double-precision defaults).
  double joint_erp = 0.2;
  double joint_cfm = 1e-10;

  // Failures (sil/failure_limits.h: the same limits as the reference plant).
  double min_hip_height_m = kPlantFailureLimits.min_hip_height_m;
  double max_torso_pitch_rad = kPlantFailureLimits.max_torso_pitch_rad;
  double max_step_duration_s = kPlantFailureLimits.max_step_duration_s;
  double max_stance_slip_m = kPlantFailureLimits.max_stance_slip_m;  // from where the stance toe touched down
  double clearance_window_m = 0.10;  // swing clearance counts while |x_swing - x_stance| <= this
  // A swing toe that touches the ground behind the stance toe ends the walk (a scuff). false: it is
  // just a contact, so a robot pushed over trips on and falls (fault campaigns: sil-plant --falls-only).
  bool fail_on_scuff = true;

  // A swing toe contact ahead of the stance toe ends the step only this long after the last
  // touchdown (about a quarter of the library's 0.56 s nominal step).
  double min_step_time_s = 0.15;

  // Height of the stance toe at reset. 0: on the ground (the plant interface's post-impact start);
  // positive values start the robot in flight, at rest at the toe, for dynamics tests.
  double initial_toe_height_m = 0.0;

  // A push and a hole (fault campaigns); none by default.
  PlantDisturbances disturbances;

  // Plant-only errors (robot profiles); the default is the robot exactly as the model describes it.
  PlantTruthErrors truth_errors;

  // Step records kept for steps() (the first this many; 0 keeps all). Long real-time runs set it so
  // the plant's memory stays flat; stepsCompleted() still counts every step.
  int max_step_records = 0;

  // dWorldQuickStep (iterative SOR) instead of dWorldStep (direct Dantzig LCP). See the README for
  // the measured speed and accuracy; dWorldStep is the default because it is the accurate one.
  bool use_quickstep = false;
  int quickstep_iterations = 50;
  double quickstep_sor_w = 1.3;
};

// True payload (kg) during the 0-based step `step`, `time_in_step_s` after its start. The plant
// asks at every step's start and before every substep, so a change takes effect within one substep.
using PayloadAtStep = std::function<double(int step, double time_in_step_s)>;

}  // namespace biped::sim
