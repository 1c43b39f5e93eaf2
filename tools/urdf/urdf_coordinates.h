// The URDF's joint angles versus the model's coordinates.
//
// The URDF is a serial tree rooted at the stance toe, so its stance-leg joints run toe -> hip:
//   URDF joint (file order)  angle in model terms
//   stance_ankle            stance tibia absolute angle = torso + stance hip + stance knee
//   stance_knee             -(model stance knee)   (femur relative to tibia)
//   stance_hip              -(model stance hip)    (torso relative to femur)
//   swing_hip, swing_knee, shoulder, elbow: equal to the model's
// The map is linear: q_model = T q_urdf and qd_model = T qd_urdf, so M_urdf = T^T M T and
// h_urdf = T^T h.
#pragma once

#include "model/coordinates.h"

namespace biped::urdf {

inline constexpr const char* kJointNames[kNumCoords] = {"stance_ankle", "stance_knee", "stance_hip", "swing_hip",
                                                        "swing_knee",   "shoulder",    "elbow"};

inline Mat7<double> modelFromUrdf() {
  Mat7<double> t = Mat7<double>::Zero();
  t(kStanceHip, 2) = -1.0;
  t(kStanceKnee, 1) = -1.0;
  t(kSwingHip, 3) = 1.0;
  t(kSwingKnee, 4) = 1.0;
  t(kShoulder, 5) = 1.0;
  t(kElbow, 6) = 1.0;
  t(kTorsoPitch, 0) = 1.0;
  t(kTorsoPitch, 1) = 1.0;
  t(kTorsoPitch, 2) = 1.0;
  return t;
}

}  // namespace biped::urdf
