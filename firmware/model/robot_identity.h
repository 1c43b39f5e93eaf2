// What commissioning (tools/commission) found the firmware's own robot to be, as its robot file
// says (firmware/commander/robot_file.h reads it): the mass distribution in link-direction form about
// the stance toe, one per stance leg (the two physical legs differ, so the model's stance and
// swing links are different bodies after each touchdown), and the IMU's mounting offset.
// Nothing here is the plant's truth: it is identified from raw sensors and the firmware's own
// commands. Fixed-size; the firmware holds one for its whole run.
#pragma once

#include <array>
#include <cstdint>

#include "model/coordinates.h"
#include "model/mass_distribution.h"

namespace biped {

struct RobotIdentity {
  std::array<MassDistribution, 2> pinned;  // indexed by the stance leg (io/sensed_state.h: 0 left, 1 right)
  bool imu_offset_known = false;
  double imu_offset_rad = 0.0;
  double imu_offset_sigma_rad = 0.0;
  // What the supervisor's estimate reads above a known calibration load on this robot (kg), with
  // the model above: the payload-equivalent of the robot's remaining errors. The supervisor
  // subtracts it from every estimate.
  double payload_bias_kg = 0.0;
  double payload_bias_sigma_kg = 0.0;
  // When the bias changes with the load (calibrated at two loads): the estimate reads
  // payload_bias_kg + payload_gain x p, payload_bias_kg then being its value at zero load.
  double payload_gain = 1.0;
  double payload_gain_sigma = 0.0;
  // The supervisor decides on the mean of this many settled windows' estimates (1: each its own):
  // commissioning sets it when the calibration's step-to-step spread is large.
  int estimate_average_windows = 1;
  std::uint64_t file_hash = 0;  // FNV-1a of the robot file's bytes (telemetry names the file)

  const MassDistribution& forStance(int stance_leg) const { return pinned[stance_leg == 0 ? 0 : 1]; }
};

}  // namespace biped
