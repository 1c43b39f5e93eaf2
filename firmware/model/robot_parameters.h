// The one parameter table of the robot. Everything (firmware, design tools, plants, URDF export)
// reads these numbers; nothing else may hold a copy.
//
// Legs and torso: RABBIT's identified parameters (Westervelt, Buche, Grizzle, IJRR 2004, Table 1;
// Chevallereau et al., IEEE CSM 2003). Arm: this project's choice (the paper's reference [29]
// publishes no numbers), see docs/model.md. Rotor inertia and joint friction are left out of the
// canonical model on purpose.
#pragma once

namespace biped {

struct LinkParameters {
  double mass_kg;
  double length_m;
  double inertia_kgm2;  // about the link's center of mass, sagittal axis
  double com_from_proximal_m;  // distance from the proximal joint along the link
};

namespace params {

inline constexpr double kGravity = 9.81;  // m/s^2

inline constexpr LinkParameters kTorsoBody{12.0, 0.625, 1.33, 0.24};  // proximal joint: hip
inline constexpr LinkParameters kFemurBody{6.8, 0.40, 0.47, 0.11};    // proximal joint: hip
inline constexpr LinkParameters kTibiaBody{3.2, 0.40, 0.20, 0.24};    // proximal joint: knee
inline constexpr LinkParameters kUpperArmBody{2.0, 0.30, 0.015, 0.15};   // proximal joint: shoulder
inline constexpr LinkParameters kForearmBody{1.5, 0.30, 0.01125, 0.15};  // proximal joint: elbow

// Shoulder on the torso axis, this far above the hip.
inline constexpr double kShoulderAboveHip_m = 0.50;

// Payload: a point mass at the forearm tip (the hand). The admissible set of the paper.
inline constexpr double kPayloadMin_kg = 0.0;
inline constexpr double kPayloadMax_kg = 0.400;

// Actuators (RABBIT: peak 150 N m at hips and knees; arm: project choice).
inline constexpr double kLegTorqueLimit_Nm = 150.0;
inline constexpr double kArmTorqueLimit_Nm = 30.0;
inline constexpr double kGearRatio = 50.0;             // documented; not in the canonical model
inline constexpr double kRotorInertia_kgm2 = 3.32e-4;  // documented; not in the canonical model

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
