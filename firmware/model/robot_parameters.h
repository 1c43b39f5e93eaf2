// The one parameter table of the robot. Everything (firmware, design tools, plants, URDF export)
// reads these numbers; nothing else may hold a copy.
//
// Legs and torso: RABBIT's identified parameters (Westervelt, Buche, Grizzle, IJRR 2004, Table 1;
// Chevallereau et al., IEEE CSM 2003). Arm: this project's choice (the paper's reference [29]
// publishes no numbers), see docs/model.md. Actuators (reflected rotor inertia, nominal joint
// friction) are part of the canonical model: the firmware knows its gears. What it cannot know
// (true friction, body errors) lives in the plant only (sil/ode, robot profiles).
#pragma once

namespace biped {

struct ActuatorParameters {
  double gear_ratio;
  double rotor_inertia_kgm2;  // motor side
  double coulomb_Nm;          // nominal joint friction, at the joint
  double viscous_Nms;         // per rad/s, at the joint
  double torque_limit_Nm;     // at the joint
  // Reflected at the joint: N^2 J (kg m^2), added on the joint's coordinate of M.
  constexpr double reflectedInertia() const { return gear_ratio * gear_ratio * rotor_inertia_kgm2; }
};

struct LinkParameters {
  double mass_kg;
  double length_m;
  double inertia_kgm2;         // about the link's center of mass, sagittal axis
  double com_from_proximal_m;  // distance from the proximal joint along the link
};

namespace params {

inline constexpr double kGravity = 9.81;  // m/s^2

inline constexpr LinkParameters kTorsoBody{12.0, 0.625, 1.33, 0.24};     // proximal joint: hip
inline constexpr LinkParameters kFemurBody{6.8, 0.40, 0.47, 0.11};       // proximal joint: hip
inline constexpr LinkParameters kTibiaBody{3.2, 0.40, 0.20, 0.24};       // proximal joint: knee
inline constexpr LinkParameters kUpperArmBody{2.0, 0.30, 0.015, 0.15};   // proximal joint: shoulder
inline constexpr LinkParameters kForearmBody{1.5, 0.30, 0.01125, 0.15};  // proximal joint: elbow

// Shoulder on the torso axis, this far above the hip.
inline constexpr double kShoulderAboveHip_m = 0.50;

// Payload: a point mass at the forearm tip (the hand). The admissible set of the paper.
inline constexpr double kPayloadMin_kg = 0.0;
inline constexpr double kPayloadMax_kg = 0.400;

// Actuators. Hips and knees: RABBIT's (Chevallereau et al. 2003: gear ratio 50, rotor inertia
// 3.32e-4 kg m^2, 0.83 kg m^2 reflected; peak 150 N m). Arm: project choice (docs/model.md), gear
// 100, rotor 1.8e-5 kg m^2 (0.18 reflected), 30 N m. Nominal friction: project choice for this
// class of harmonic/planetary drive (docs/model.md): 1.5 N m Coulomb and 0.3 N m s/rad viscous at
// hips and knees, 0.2 N m and 0.05 N m s/rad at the arm.
inline constexpr ActuatorParameters kLegActuator{50.0, 3.32e-4, 1.5, 0.3, 150.0};
inline constexpr ActuatorParameters kArmActuator{100.0, 1.8e-5, 0.2, 0.05, 30.0};
inline constexpr double kLegTorqueLimit_Nm = kLegActuator.torque_limit_Nm;
inline constexpr double kArmTorqueLimit_Nm = kArmActuator.torque_limit_Nm;
// Coulomb friction uses a smooth sign, tanh(qd / this): smooth for the design's derivatives and
// the integrators, and within 1% of the full value above 2.6 times this rate.
inline constexpr double kFrictionSmoothing_radps = 0.05;

// Joint ranges (model coordinates, radians; see docs/model.md for signs).
// Knees flex positively and may not hyperextend.
inline constexpr double kKneeMin_rad = 0.0;
inline constexpr double kKneeMax_rad = 2.5;
inline constexpr double kHipMin_rad = -2.6;
inline constexpr double kHipMax_rad = 2.6;
// The arm carries: the shoulder stays within 1.5 rad of hanging straight down; the elbow bends
// one way only (forearm forward, a negative rotation), from straight to 2.4 rad.
inline constexpr double kShoulderMin_rad = -1.5;
inline constexpr double kShoulderMax_rad = 1.5;
inline constexpr double kElbowMin_rad = -2.4;
inline constexpr double kElbowMax_rad = 0.0;
// The hand stays at least this far in front of the hip (x, metres).
inline constexpr double kHandAheadOfHipMin_m = 0.05;

inline constexpr double kLegsAndTorsoMass_kg = kTorsoBody.mass_kg + 2 * kFemurBody.mass_kg + 2 * kTibiaBody.mass_kg;
inline constexpr double kRobotMass_kg = kLegsAndTorsoMass_kg + kUpperArmBody.mass_kg + kForearmBody.mass_kg;

}  // namespace params
}  // namespace biped
