// The named trips: each latches safe mode until the firmware is armed again (docs/safety.md has
// the state machine, every threshold and the test that shows it).
#pragma once

#include <cstdint>

namespace biped {

enum class Trip : std::int8_t {
  kNone = 0,
  kStale = 1,             // no valid state for stale_ms (a lost stream, not a fallen robot)
  kFall = 2,              // torso pitch or hip height beyond its limit
  kMissedTouchdown = 3,   // phase s beyond its limit, or a step longer than 2x the gait's
  kJointPosition = 4,     // a joint beyond its range (a real reading, not a garbage one)
  kJointRate = 5,         // a joint rate beyond its limit
  kTorqueSaturation = 6,  // torque saturated for saturation_ms in a row
  kInvalidControl = 7,    // non-finite torque or a singular decoupling matrix
  kOverrun = 8,           // overrun_ticks consecutive loop overruns
  kClockError = 9,        // clock_nanosleep failed (not EINTR)
  kReceiveError = 10,     // lcm_handle_timeout failed repeatedly
  kDisarm = 11,           // an operator's disarm command
};
inline constexpr int kNumTrips = 12;

inline const char* tripName(Trip t) {
  static const char* names[kNumTrips] = {"none",
                                         "stale",
                                         "fall",
                                         "missed_touchdown",
                                         "joint_position",
                                         "joint_rate",
                                         "torque_saturation",
                                         "invalid_control",
                                         "overrun",
                                         "clock_error",
                                         "receive_error",
                                         "disarm"};
  const int i = static_cast<int>(t);
  return i >= 0 && i < kNumTrips ? names[i] : "unknown";
}

// Thresholds (defaults measured against the ODE SIL walks, see docs/safety.md for the margins).
struct TripLimits {
  double max_torso_pitch_rad = 0.7;
  double min_hip_height_m = 0.55;
  double max_phase = 1.5;               // normalized phase s of the active gait
  double max_step_time_factor = 2.0;    // x the active gait's nominal step duration
  double joint_range_margin_rad = 0.2;  // beyond the joint limits of robot_parameters.h
  double max_joint_rate_rad_s = 40.0;
  double saturation_ms = 100.0;  // sensor time with torque saturated on every state
  int overrun_ticks = 5;         // consecutive ticks whose execution ran past the deadline
};

}  // namespace biped
