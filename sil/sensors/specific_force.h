// The accelerometer's truth: the IMU point's acceleration (finite difference of its world
// velocity over the sampling interval) minus gravity, in the IMU's frame (the torso turned by the
// mounting offset: a mis-mounted IMU measures along its own axes). The first sample, with no
// previous velocity, is taken at zero acceleration.
#pragma once

#include <cmath>

#include "model/robot_parameters.h"

namespace biped::sim {

class SpecificForce {
 public:
  // velocity: world (x, z) m/s at time_s; frame_pitch: the IMU frame's angle from vertical (rad,
  // a rotation about +y, positive tilting z toward +x).
  void update(const double (&velocity)[2], double time_s, double frame_pitch, double (&out)[2]) {
    double a[2] = {0.0, 0.0};
    if (have_last_ && time_s > last_time_)
      for (int i = 0; i < 2; ++i) a[i] = (velocity[i] - last_velocity_[i]) / (time_s - last_time_);
    for (int i = 0; i < 2; ++i) last_velocity_[i] = velocity[i];
    last_time_ = time_s;
    have_last_ = true;
    const double fx = a[0], fz = a[1] + params::kGravity;  // specific force = a - g, g = (0, -9.81)
    const double c = std::cos(frame_pitch), s = std::sin(frame_pitch);
    out[0] = c * fx - s * fz;  // R(frame_pitch)^T f
    out[1] = s * fx + c * fz;
  }

 private:
  double last_velocity_[2] = {0.0, 0.0};
  double last_time_ = 0.0;
  bool have_last_ = false;
};

}  // namespace biped::sim
