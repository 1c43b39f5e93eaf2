// The phase variable: theta, the angle of the stance-toe-to-hip line from vertical.
// Femur and tibia have equal length, so the toe-to-hip line bisects the knee and
// theta = torso pitch + stance hip + stance knee / 2 exactly: linear in q.
#pragma once

#include "model/coordinates.h"
#include "model/robot_parameters.h"

namespace biped {

static_assert(params::kFemurBody.length_m == params::kTibiaBody.length_m,
              "theta is linear in q only for equal femur and tibia lengths");

// theta = c^T q
inline constexpr double kThetaCoefficients[kNumCoords] = {1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0};

template <typename S>
S stanceLegAngle(const Vec7<S>& v) {
  return v[kTorsoPitch] + v[kStanceHip] + S(0.5) * v[kStanceKnee];
}

// The torso pitch that puts the stance leg at angle theta, given the actuated joints.
template <typename S>
S torsoPitchForTheta(const S& theta, const S& stance_hip, const S& stance_knee) {
  return theta - stance_hip - S(0.5) * stance_knee;
}

}  // namespace biped
