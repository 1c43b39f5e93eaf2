// The torso's absolute pitch from the encoders alone, when both toes stand on flat ground (at
// touchdown): the line between the toes is level, and every link angle is the torso pitch plus
// relative joint angles, so the toe-to-toe vector turns rigidly with the pitch. Accurate to the
// encoders (a few 1e-5 rad at 17 bits), once a step: the anchor that fixes the IMU's mounting
// offset and the gyro's bias drift (estimation/torso_pitch_filter.h).
#pragma once

#include <cmath>

#include "model/body_points.h"
#include "model/planar_kinematics.h"

namespace biped {

// The swing toe relative to the stance toe with the torso pitch set to zero (x forward, z up).
inline Vec2<double> swingToeAtZeroPitch(Vec7<double> q) {
  q[kTorsoPitch] = 0.0;
  return pointPosition<double>(pinned::kSwingToe, LinkTrig<double>(q, Vec7<double>::Zero()));
}

// q: model coordinates (stance leg = the leg that was stance before the touchdown); q's torso
// pitch is ignored. Returns the pitch that puts both toes at the same height.
inline double toeLinePitch(const Vec7<double>& q) {
  const Vec2<double> d = swingToeAtZeroPitch(q);
  // Turning every link by phi maps (x, z) to (x cos phi + z sin phi, -x sin phi + z cos phi):
  // the swing toe is level with the stance toe (the origin) for tan phi = z / x, whichever toe is
  // ahead (before an impact the swing toe is, after it the old stance toe is behind).
  return std::atan(d[1] / d[0]);
}

}  // namespace biped
