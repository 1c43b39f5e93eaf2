#include "commander/trip_monitor.h"

#include <algorithm>
#include <cmath>

#include "model/planar_kinematics.h"

namespace biped {

void TripMonitor::restart(double time_s) {
  step_start_s_ = time_s;
  saturated_since_s_ = -1;
}

Trip TripMonitor::checkState(const SensedState& s, const Vec7<double>& q_model) {
  using namespace params;
  const double pitch = std::abs(s.torso_pitch);
  const double hip_z = pointPosition(pinned::kHip, LinkTrig<double>(q_model, Vec7<double>::Zero()))[1];
  margins_.max_torso_pitch_rad = std::max(margins_.max_torso_pitch_rad, pitch);
  margins_.min_hip_height_m = std::min(margins_.min_hip_height_m, hip_z);
  const double lo[kNumPhysicalJoints] = {kHipMin_rad,  kKneeMin_rad,     kHipMin_rad,
                                         kKneeMin_rad, kShoulderMin_rad, kElbowMin_rad};
  const double hi[kNumPhysicalJoints] = {kHipMax_rad,  kKneeMax_rad,     kHipMax_rad,
                                         kKneeMax_rad, kShoulderMax_rad, kElbowMax_rad};
  double excess = -10, rate = 0;
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    excess = std::max({excess, s.joint_position[j] - hi[j], lo[j] - s.joint_position[j]});
    rate = std::max(rate, std::abs(s.joint_velocity[j]));
  }
  margins_.max_joint_excess_rad = std::max(margins_.max_joint_excess_rad, excess);
  margins_.max_joint_rate_rad_s = std::max(margins_.max_joint_rate_rad_s, rate);
  if (pitch > limits_.max_torso_pitch_rad || hip_z < limits_.min_hip_height_m) return Trip::kFall;
  if (excess > limits_.joint_range_margin_rad) return Trip::kJointPosition;
  if (rate > limits_.max_joint_rate_rad_s) return Trip::kJointRate;
  return Trip::kNone;
}

Trip TripMonitor::checkTick(const SensedState& s, const WalkingController::Tick& t, const GaitParameters& active) {
  bool finite = t.control.valid;
  for (int j = 0; j < kNumPhysicalJoints; ++j) finite = finite && std::isfinite(t.command.torque[j]);
  if (!finite) return Trip::kInvalidControl;
  const Trip state_trip = checkState(s, t.q);
  if (state_trip != Trip::kNone) return state_trip;

  if (t.touchdown) step_start_s_ = s.time_s;
  const double step_factor = (s.time_s - step_start_s_) / active.step_duration_s;
  margins_.max_phase = std::max(margins_.max_phase, t.control.s);
  margins_.max_step_time_factor = std::max(margins_.max_step_time_factor, step_factor);
  if (t.control.s > limits_.max_phase || step_factor > limits_.max_step_time_factor) return Trip::kMissedTouchdown;

  if (!t.control.saturated) {
    saturated_since_s_ = -1;
  } else {
    if (saturated_since_s_ < 0) saturated_since_s_ = s.time_s;
    const double ms = (s.time_s - saturated_since_s_) * 1e3;
    margins_.max_saturated_ms = std::max(margins_.max_saturated_ms, ms);
    if (ms >= limits_.saturation_ms) return Trip::kTorqueSaturation;
  }
  return Trip::kNone;
}

}  // namespace biped
