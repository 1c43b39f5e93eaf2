// The firmware's own state estimate from the robot's raw sensors (docs/estimation.md): joint
// velocities from the encoders (joint_velocity_filter.h), torso pitch and pitch rate from the
// gyro, the IMU's pitch output and the leg kinematics (torso_pitch_filter.h, toe_line_pitch.h).
// Runs once per state the tick uses; static memory, no allocation.
#pragma once

#include <cstdint>
#include <string>

#include "estimation/ground_slope.h"
#include "estimation/joint_velocity_filter.h"
#include "estimation/torso_pitch_filter.h"
#include "model/coordinates.h"
#include "sensing/sensed_state.h"

namespace biped {

// measured: the stream's own velocities (if it has them) and the IMU's pitch, as the ideal SIL
// publishes them exactly; estimated: the filters' pitch and rate, filtered velocities unless the
// stream measures them; auto (default): estimated when the stream carries no joint velocities,
// which is what a robot's raw sensor stream looks like.
enum class EstimationMode : int { kAuto = 0, kMeasured = 1, kEstimated = 2 };
const char* estimationModeName(EstimationMode m);
bool parseEstimationMode(const char* text, EstimationMode& out);
// "impact-map" (true) or "filter" (false): EstimationSettings::impact_map_velocities.
bool parseTouchdownVelocity(const std::string& text, bool& impact_map);

struct EstimationSettings {
  EstimationMode mode = EstimationMode::kAuto;
  VelocityFilterSettings velocity;
  PitchFilterSettings pitch;
  int max_gap_periods = 5;  // longer gaps between states restart the velocity filter
  // Ticks from a sensor sample to the tick that uses it (sampling, bus): the supervisor pairs each
  // state with the torque applied from its instant on. Applies when estimating (the ideal SIL's
  // exact state has none); the realistic profile's is 1 (--sensor-latency-ticks). At most 3.
  int sensor_latency_ticks = 1;
  double max_toe_line_jump_rad = 0.15;  // a toe-line fix this far from the estimate is refused
  // At a confirmed touchdown with filtered velocities, restart the velocity filter on the model's
  // impact map of the pre-impact estimate (false: the filter follows the jump on its own, lagging
  // it by a few ticks, which the control law's derivative term turns into a torque spike).
  bool impact_map_velocities = true;
  // With motor-side encoders (compliant gears): the control law's derivative term, on the motors'
  // rates, bounded per joint at this fraction of the joint's torque limit (0.05: 7.5 N m on the
  // legs, 1.5 N m on the arm), so the impact's ringing of the gears does not put every touchdown
  // at the torque limit (docs/estimation.md, "Collocated damping"). Off (0, unbounded) by default:
  // on harsh robots downhill the bound takes the braking the walk needs, and they fall.
  double motor_damping_bound_fraction = 0.0;
  static constexpr double kBoundedMotorDampingFraction = 0.05;  // the measured level
  // The toe line's ground: level (default) or a slope estimated once the IMU offset is known.
  GroundSlopeSettings slope;
};

struct EstimatorCounters {
  std::int64_t states = 0;
  std::int64_t gaps_bridged = 0;       // states more than one period apart, interpolated
  std::int64_t velocity_restarts = 0;  // gaps too long (or time going back): filter restarted
  std::int64_t pitch_skipped = 0;      // states the pitch filter refused (non-finite, bad dt)
  std::int64_t toe_line_fixes = 0;
  std::int64_t toe_line_refused = 0;
  std::int64_t warm_starts = 0;          // armings that continued the running estimate
  std::int64_t source_flag_changes = 0;  // states whose velocity flag contradicts the latched source
  std::int64_t slope_updates = 0;        // toe lines taken less the estimated slope (beyond the level band)
};

class StateEstimator {
 public:
  explicit StateEstimator(const EstimationSettings& s = EstimationSettings{});

  // A new start (arming). The pitch source (estimated or measured, --estimation auto) is decided
  // here and kept until the next arming. If the estimate has followed the stream up to this state
  // (observe() while disarmed, a gap of at most max_gap_periods), it continues: the joint
  // velocities are the filter's, not zero. Otherwise the filters restart from this state, keeping
  // what is a constant of the robot (the gyro bias, the IMU mounting offset and their covariance)
  // once they have been estimated. The toe line fixes the pitch with both switches closed, or, while
  // the mounting offset is not yet known, at a step's start (stance switch closed, the swing toe
  // behind the stance toe); a robot that knows its offset takes no fix from a swing foot that may
  // be in the air (a re-arming mid-step). Returns the estimate for this first state.
  SensedState reset(const SensedState& raw, Leg stance);
  // Every state while the walking controller is not armed: the filters keep following the robot.
  void observe(const SensedState& raw);
  // Arming on this state would have an absolute pitch reference: the pitch is measured, the
  // mounting offset is known (commissioned or estimated on earlier steps, sigma at most
  // kKnownOffsetSigma_rad), or reset() would take a toe-line fix. Without one, step 1 would walk on
  // the IMU's raw pitch, its offset and all.
  bool hasPitchReference(const SensedState& raw, Leg stance) const;
  static constexpr double kKnownOffsetSigma_rad = 0.01;
  // The state the controller and the supervisor use.
  SensedState update(const SensedState& raw);
  // The swing foot's switch closed between the state before (q_before) and this one (q_now), both
  // in the step's model coordinates with the estimated pitch: the toes were level at the impact,
  // between the two. Remembers the pitch error the toe line shows there, for touchdownFix.
  void noteSwingContact(const Vec7<double>& q_before, const Vec7<double>& q_now);
  // A touchdown: the toe line fixes the pitch, from the noted contact if there is one this step
  // (carried to now: the estimate plus the error seen then), else from q now (model coordinates
  // of the step that ends). Returns whether the fix was taken.
  bool touchdownFix(const Vec7<double>& q_before_swap);
  // A confirmed touchdown with filtered velocities: the joints' velocities right after the
  // impact (physical order; from the model's impact map). The filter continues from them, so the
  // control law does not act for ~5 ms on a velocity that lags the impact's jump.
  void setJointVelocities(const double* velocity);

  bool estimatingPitch() const { return estimating_pitch_; }
  // The last state's joint velocities came from the filter (the stream had none).
  bool velocitiesFiltered() const { return velocities_filtered_; }
  // The rotors' rates (physical order, joint side), filtered from the motor-side encoders like the
  // joints' (joint_velocity_filter.h), for the control law's collocated damping (docs/estimation.md);
  // nullptr when the last state had no usable motor positions. A touchdown leaves them alone: a
  // compliant gear keeps the impact's jump off the rotor.
  const double* motorVelocities() const { return motor_valid_ ? motor_velocity_out_ : nullptr; }
  // The pitch rate through the velocity filter's low-pass: delayed like the filtered joint
  // velocities, for the supervisor's residual.
  double lowPassedPitchRate() const { return rate_low_passed_; }
  const LowPass2Coefficients& lowPass() const { return low_pass_; }
  const TorsoPitchFilter& pitchFilter() const { return pitch_; }
  const GroundSlope& groundSlope() const { return slope_; }
  const EstimatorCounters& counters() const { return counters_; }
  const EstimationSettings& settings() const { return settings_; }

 private:
  void updateVelocities(const SensedState& raw, double dt);
  void updateMotorVelocities(const SensedState& raw, long periods);  // 0: restart (an implausible gap)
  SensedState output(const SensedState& raw);
  bool estimatesPitchFor(const SensedState& raw) const;
  bool warmFor(const SensedState& raw) const;
  bool startToeLineWanted(const SensedState& raw, Leg stance) const;
  void restartFilters(const SensedState& raw);  // from this state, keeping the robot's constants
  void advance(const SensedState& raw);         // one state through the filters

  EstimationSettings settings_;
  JointVelocityFilter<kNumPhysicalJoints> velocity_;
  TorsoPitchFilter pitch_;
  GroundSlope slope_;
  EstimatorCounters counters_;
  double last_time_s_ = 0.0;
  double last_position_[kNumPhysicalJoints] = {};
  double velocity_out_[kNumPhysicalJoints] = {};
  JointVelocityFilter<kNumPhysicalJoints> motor_velocity_;
  double last_motor_position_[kNumPhysicalJoints] = {};
  double motor_velocity_out_[kNumPhysicalJoints] = {};
  bool motor_started_ = false;  // the motor filter follows the stream (its last state had motor positions)
  bool motor_valid_ = false;
  bool have_last_ = false;
  bool filter_started_ = false;  // the pitch filter has run: its bias and offset are the robot's
  bool estimating_pitch_ = false;
  bool velocities_filtered_ = false;
  LowPass2Coefficients low_pass_;
  LowPass2State<double> rate_filter_{};
  double rate_low_passed_ = 0.0;
  bool have_contact_error_ = false;
  double contact_error_ = 0.0;  // toe-line pitch minus the estimate, at the noted contact
};

}  // namespace biped
