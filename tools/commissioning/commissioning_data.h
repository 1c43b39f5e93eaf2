// What commissioning records of a walk: only what the firmware has (its estimated state from raw
// sensors and its own motor commands), one row a control tick, plus what its pitch filter learned
// of the IMU's mounting offset. Never the plant's truth.
#pragma once

#include <vector>

#include "model/coordinates.h"

namespace biped::commission {

struct TickRecord {
  double time_s = 0.0;                          // the state's sensor time
  int stance = 0;                               // 0 left, 1 right: the stance leg the model coordinates are relative to
  int step = 0;                                 // steps completed (a new step starts at each touchdown)
  Vec7<double> q = Vec7<double>::Zero();        // model coordinates, the firmware's estimate
  Vec6<double> u_motor = Vec6<double>::Zero();  // the motor torque commanded (model coordinates)
  double pitch_rate = 0.0;  // the torso's pitch rate as the firmware has it (the gyro less its bias)
};

struct WalkRecord {
  double payload_kg = 0.0;  // the known load carried (0, or a calibration mass)
  int latency_ticks = 0;    // the firmware's own sensor-latency setting
  double tick_s = 1e-3;
  std::vector<TickRecord> ticks;
  double imu_offset_rad = 0.0;  // the pitch filter's estimate at the walk's end, and its sigma
  double imu_offset_sigma_rad = 0.0;
  bool estimated_pitch = false;  // the pitch filter ran (raw IMU); else the offset says nothing
};

}  // namespace biped::commission
