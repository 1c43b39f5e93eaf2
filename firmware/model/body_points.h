// Points of the robot as linear combinations of link directions.
//
// A point P is written P = base + sum_l c[l] * u(phi_l), u(phi) = (sin phi, cos phi) in (x, z),
// with phi_l the absolute angle of link l. Coefficients are built from the parameter table only.
// Links that hang from their proximal joint (legs from the hip, arm from the shoulder) get
// negative coefficients; the torso points up from the hip.
#pragma once

#include <array>

#include "model/coordinates.h"
#include "model/robot_parameters.h"

namespace biped {

struct PointCoefficients {
  std::array<double, kNumLinks> c{};

  constexpr PointCoefficients plus(const PointCoefficients& o) const {
    PointCoefficients r;
    for (int i = 0; i < kNumLinks; ++i) r.c[i] = c[i] + o.c[i];
    return r;
  }
  constexpr PointCoefficients minus(const PointCoefficients& o) const {
    PointCoefficients r;
    for (int i = 0; i < kNumLinks; ++i) r.c[i] = c[i] - o.c[i];
    return r;
  }
  constexpr PointCoefficients scaled(double s) const {
    PointCoefficients r;
    for (int i = 0; i < kNumLinks; ++i) r.c[i] = c[i] * s;
    return r;
  }
};

constexpr PointCoefficients alongLink(LinkId link, double distance) {
  PointCoefficients p;
  p.c[link] = distance;
  return p;
}

// Points relative to the hip.
namespace hip_relative {
using params::kFemurBody;
using params::kForearmBody;
using params::kShoulderAboveHip_m;
using params::kTibiaBody;
using params::kTorsoBody;
using params::kUpperArmBody;
inline constexpr PointCoefficients kHip{};
inline constexpr PointCoefficients kTorsoCom = alongLink(kTorso, kTorsoBody.com_from_proximal_m);
inline constexpr PointCoefficients kShoulderJoint = alongLink(kTorso, kShoulderAboveHip_m);

inline constexpr PointCoefficients kStanceKneeJoint = alongLink(kStanceFemur, -kFemurBody.length_m);
inline constexpr PointCoefficients kStanceFemurCom = alongLink(kStanceFemur, -kFemurBody.com_from_proximal_m);
inline constexpr PointCoefficients kStanceTibiaCom =
    kStanceKneeJoint.plus(alongLink(kStanceTibia, -kTibiaBody.com_from_proximal_m));
inline constexpr PointCoefficients kStanceToe = kStanceKneeJoint.plus(alongLink(kStanceTibia, -kTibiaBody.length_m));

inline constexpr PointCoefficients kSwingKneeJoint = alongLink(kSwingFemur, -kFemurBody.length_m);
inline constexpr PointCoefficients kSwingFemurCom = alongLink(kSwingFemur, -kFemurBody.com_from_proximal_m);
inline constexpr PointCoefficients kSwingTibiaCom =
    kSwingKneeJoint.plus(alongLink(kSwingTibia, -kTibiaBody.com_from_proximal_m));
inline constexpr PointCoefficients kSwingToe = kSwingKneeJoint.plus(alongLink(kSwingTibia, -kTibiaBody.length_m));

inline constexpr PointCoefficients kUpperArmCom =
    kShoulderJoint.plus(alongLink(kUpperArm, -kUpperArmBody.com_from_proximal_m));
inline constexpr PointCoefficients kElbowJoint = kShoulderJoint.plus(alongLink(kUpperArm, -kUpperArmBody.length_m));
inline constexpr PointCoefficients kForearmCom =
    kElbowJoint.plus(alongLink(kForearm, -kForearmBody.com_from_proximal_m));
inline constexpr PointCoefficients kHand = kElbowJoint.plus(alongLink(kForearm, -kForearmBody.length_m));
}  // namespace hip_relative

// A rigid body of the canonical model: where its COM is, its mass, and its rotational inertia.
struct BodyDescription {
  LinkId link;
  PointCoefficients com_from_hip;
  double mass_kg;
  double inertia_kgm2;
};

inline constexpr std::array<BodyDescription, kNumLinks> kBodies = {{
    {kTorso, hip_relative::kTorsoCom, params::kTorsoBody.mass_kg, params::kTorsoBody.inertia_kgm2},
    {kStanceFemur, hip_relative::kStanceFemurCom, params::kFemurBody.mass_kg, params::kFemurBody.inertia_kgm2},
    {kStanceTibia, hip_relative::kStanceTibiaCom, params::kTibiaBody.mass_kg, params::kTibiaBody.inertia_kgm2},
    {kSwingFemur, hip_relative::kSwingFemurCom, params::kFemurBody.mass_kg, params::kFemurBody.inertia_kgm2},
    {kSwingTibia, hip_relative::kSwingTibiaCom, params::kTibiaBody.mass_kg, params::kTibiaBody.inertia_kgm2},
    {kUpperArm, hip_relative::kUpperArmCom, params::kUpperArmBody.mass_kg, params::kUpperArmBody.inertia_kgm2},
    {kForearm, hip_relative::kForearmCom, params::kForearmBody.mass_kg, params::kForearmBody.inertia_kgm2},
}};

// Points relative to the stance toe (the origin of the pinned model).
inline constexpr PointCoefficients fromStanceToe(const PointCoefficients& from_hip) {
  return from_hip.minus(hip_relative::kStanceToe);
}

}  // namespace biped
