#include "estimation/state_estimator.h"

#include <cmath>
#include <cstring>

#include "estimation/stance_tracker.h"
#include "estimation/toe_line_pitch.h"

namespace biped {

const char* estimationModeName(EstimationMode m) {
  switch (m) {
    case EstimationMode::kAuto:
      return "auto";
    case EstimationMode::kMeasured:
      return "measured";
    case EstimationMode::kEstimated:
      return "estimated";
  }
  return "?";
}

bool parseEstimationMode(const char* text, EstimationMode& out) {
  for (EstimationMode m : {EstimationMode::kAuto, EstimationMode::kMeasured, EstimationMode::kEstimated})
    if (std::strcmp(text, estimationModeName(m)) == 0) {
      out = m;
      return true;
    }
  return false;
}

bool parseTouchdownVelocity(const std::string& text, bool& impact_map) {
  if (text != "impact-map" && text != "filter") return false;
  impact_map = text == "impact-map";
  return true;
}

StateEstimator::StateEstimator(const EstimationSettings& s)
    : settings_(s),
      velocity_(s.velocity),
      pitch_(s.pitch),
      slope_(s.slope),
      motor_velocity_(s.velocity),
      low_pass_(s.velocity.lowPass()) {}

bool StateEstimator::estimatesPitchFor(const SensedState& raw) const {
  return settings_.mode == EstimationMode::kEstimated ||
         (settings_.mode == EstimationMode::kAuto && !raw.has_joint_velocity);
}

bool StateEstimator::warmFor(const SensedState& raw) const {
  if (!have_last_) return false;
  const double periods = (raw.time_s - last_time_s_) * settings_.velocity.rate_hz;
  return periods > 0.5 && periods < settings_.max_gap_periods + 0.5;
}

bool StateEstimator::startToeLineWanted(const SensedState& raw, Leg stance) const {
  if (!raw.foot_contact[stance]) return false;
  if (raw.foot_contact[otherLeg(stance)]) return true;
  // Arming starts a step: the robot stands in a step's start, the gait's post-impact state, with
  // both toes on the ground. The new swing foot carries next to no load there, so its switch may
  // read open (48 of 180 ODE starts); with the swing toe behind the stance toe the toe line is
  // taken all the same, unless the offset is known: then a swing foot that may be in the air (a
  // re-arming mid-step) is not worth the risk (docs/estimation.md, "Start-up").
  if (pitch_.offsetSigma() <= kKnownOffsetSigma_rad) return false;
  Vec7<double> q, qd;
  StanceTracker(stance).toModel(raw, q, qd);
  q[kTorsoPitch] = pitch_.pitch();
  return swingToeAtZeroPitch(q)[0] < 0.0;
}

bool StateEstimator::hasPitchReference(const SensedState& raw, Leg stance) const {
  return !estimatesPitchFor(raw) || pitch_.offsetSigma() <= kKnownOffsetSigma_rad || startToeLineWanted(raw, stance);
}

void StateEstimator::restartFilters(const SensedState& raw) {
  velocity_.reset(raw.joint_position, raw.has_joint_velocity ? raw.joint_velocity : nullptr);
  for (int j = 0; j < kNumPhysicalJoints; ++j) {
    last_position_[j] = raw.joint_position[j];
    velocity_out_[j] = raw.has_joint_velocity ? raw.joint_velocity[j] : 0.0;
  }
  motor_started_ = false;
  updateMotorVelocities(raw, 0);
  last_time_s_ = raw.time_s;
  have_last_ = true;
  const double imu = std::isfinite(raw.torso_pitch) ? raw.torso_pitch : 0.0;
  const double gyro = std::isfinite(raw.torso_pitch_rate) ? raw.torso_pitch_rate : 0.0;
  if (filter_started_) {
    pitch_.restartPitch(imu, gyro);  // the bias and the offset are the robot's: kept
  } else {
    pitch_.reset(imu, gyro);
  }
  filter_started_ = true;
  slope_.reset();  // the ground under a restarted robot is not known
  rate_filter_.settle(raw.torso_pitch_rate);
  rate_low_passed_ = raw.torso_pitch_rate;
}

SensedState StateEstimator::reset(const SensedState& raw, Leg stance) {
  estimating_pitch_ = estimatesPitchFor(raw);
  if (warmFor(raw)) {
    ++counters_.warm_starts;
    advance(raw);
  } else {
    restartFilters(raw);
  }
  have_contact_error_ = false;
  if (startToeLineWanted(raw, stance)) {
    Vec7<double> q, qd;
    StanceTracker(stance).toModel(raw, q, qd);
    q[kTorsoPitch] = pitch_.pitch();
    touchdownFix(q);
  }
  return output(raw);
}

void StateEstimator::observe(const SensedState& raw) {
  if (!have_last_) {
    estimating_pitch_ = estimatesPitchFor(raw);
    restartFilters(raw);
    return;
  }
  update(raw);
}

namespace {
// A filter needs one sample a period: the periods - 1 states that did not arrive (superseded or
// lost) get the straight line between the last position and this one, then this one.
void feedAcrossGap(JointVelocityFilter<kNumPhysicalJoints>& filter, const double* last, const double* now, long periods,
                   double* velocity) {
  double sample[kNumPhysicalJoints];
  for (long k = 1; k < periods; ++k) {
    const double a = static_cast<double>(k) / static_cast<double>(periods);
    for (int j = 0; j < kNumPhysicalJoints; ++j) sample[j] = last[j] + a * (now[j] - last[j]);
    filter.update(sample, velocity);
  }
  filter.update(now, velocity);
}
}  // namespace

void StateEstimator::updateVelocities(const SensedState& raw, double dt) {
  const double period = 1.0 / settings_.velocity.rate_hz;
  const double periods = dt / period;
  // Checked before rounding: a NaN or astronomically large gap (a fuzzed time stamp) restarts.
  const bool plausible = periods > 0.5 && periods < settings_.max_gap_periods + 0.5;
  const long n = plausible ? std::lround(periods) : 0;
  if (!plausible) {
    // Time went back, stood still or jumped: restart at rest-free, keeping the last velocities.
    velocity_.reset(raw.joint_position, velocity_out_);
    ++counters_.velocity_restarts;
    updateMotorVelocities(raw, 0);
    return;
  }
  // States that did not arrive (a superseded or lost state): the filter still needs one sample a
  // period, so it gets the straight line between the two it has.
  if (n > 1) ++counters_.gaps_bridged;
  feedAcrossGap(velocity_, last_position_, raw.joint_position, n, velocity_out_);
  updateMotorVelocities(raw, n);
}

namespace {
bool motorPositionsUsable(const SensedState& raw) {
  if (!raw.has_motor_position) return false;
  for (double m : raw.motor_position)
    if (!std::isfinite(m)) return false;
  return true;
}
}  // namespace

// The motor encoders through their own filter, gaps bridged as the joints' are. A state without
// (usable) motor positions stops it; the next one restarts it at the joints' rates (the rotors
// turn with their joints but for the gear's deflection), as does an implausible gap (periods 0).
void StateEstimator::updateMotorVelocities(const SensedState& raw, long periods) {
  motor_valid_ = motorPositionsUsable(raw);
  if (!motor_valid_) {
    motor_started_ = false;
    return;
  }
  if (!motor_started_ || periods <= 0) {
    motor_velocity_.reset(raw.motor_position, motor_started_ ? motor_velocity_out_ : velocity_out_);
    for (int j = 0; j < kNumPhysicalJoints; ++j) {
      if (!motor_started_) motor_velocity_out_[j] = velocity_out_[j];
      last_motor_position_[j] = raw.motor_position[j];
    }
    motor_started_ = true;
    return;
  }
  feedAcrossGap(motor_velocity_, last_motor_position_, raw.motor_position, periods, motor_velocity_out_);
  for (int j = 0; j < kNumPhysicalJoints; ++j) last_motor_position_[j] = raw.motor_position[j];
}

void StateEstimator::advance(const SensedState& raw) {
  const double dt = raw.time_s - last_time_s_;
  updateVelocities(raw, dt);
  if (!pitch_.tick(dt, raw.torso_pitch_rate, raw.torso_pitch)) ++counters_.pitch_skipped;
  for (int j = 0; j < kNumPhysicalJoints; ++j) last_position_[j] = raw.joint_position[j];
  last_time_s_ = raw.time_s;
  have_last_ = true;
  filter_started_ = true;
}

SensedState StateEstimator::update(const SensedState& raw) {
  ++counters_.states;
  if (!have_last_) return reset(raw, kLeftLeg);
  if (estimatesPitchFor(raw) != estimating_pitch_) ++counters_.source_flag_changes;
  advance(raw);
  const SensedState out = output(raw);
  rate_low_passed_ = rate_filter_.step(low_pass_, out.torso_pitch_rate);
  return out;
}

SensedState StateEstimator::output(const SensedState& raw) {
  SensedState out = raw;
  velocities_filtered_ = !raw.has_joint_velocity;
  if (!raw.has_joint_velocity)
    for (int j = 0; j < kNumPhysicalJoints; ++j) out.joint_velocity[j] = velocity_out_[j];
  out.has_joint_velocity = true;
  if (estimating_pitch_) {
    out.torso_pitch = pitch_.pitch();
    out.torso_pitch_rate = pitch_.pitchRate();
  }
  return out;
}

void StateEstimator::setJointVelocities(const double* velocity) {
  for (int j = 0; j < kNumPhysicalJoints; ++j)
    if (!std::isfinite(velocity[j])) return;
  velocity_.resetMoving(last_position_, velocity, 1.0 / settings_.velocity.rate_hz);
  for (int j = 0; j < kNumPhysicalJoints; ++j) velocity_out_[j] = velocity[j];
}

void StateEstimator::noteSwingContact(const Vec7<double>& q_before, const Vec7<double>& q_now) {
  // Before the impact the swing toe is still above the ground, after it the old stance toe has
  // begun to lift: the two toe lines err by about as much on either side (0.3-1 mrad each at
  // 1 kHz on the ODE plant, docs/estimation.md), their mean much less.
  const double before = toeLinePitch(q_before) - q_before[kTorsoPitch];
  const double now = toeLinePitch(q_now) - q_now[kTorsoPitch];
  if (!std::isfinite(before) || !std::isfinite(now)) return;
  contact_error_ = 0.5 * (before + now);
  have_contact_error_ = true;
}

bool StateEstimator::touchdownFix(const Vec7<double>& q_before_swap) {
  const double toe_line = have_contact_error_ ? pitch_.pitch() + contact_error_ : toeLinePitch(q_before_swap);
  have_contact_error_ = false;
  if (!std::isfinite(toe_line) || std::abs(toe_line - pitch_.pitch()) > settings_.max_toe_line_jump_rad) {
    ++counters_.toe_line_refused;
    return false;
  }
  if (settings_.slope.enabled && pitch_.offsetSigma() <= kKnownOffsetSigma_rad) {
    // The offset is known, so the toe line's disagreement with the IMU is the ground's: the slope
    // takes it, and, once it is beyond the level band, the pitch gets the toe line less the slope,
    // as uncertain as the slope is. Inside the band the fix is the level one, bit for bit.
    const double toe_var = pitch_.toeLineVariance();
    const double pitch_var = pitch_.pitchSigma() * pitch_.pitchSigma();
    // An outlier is refused whether the slope applies or not: a ramp's first toe line may be one
    // (its prior has shrunk on level ground), and taken as level it would be a pitch offset.
    if (!slope_.update(toe_line - pitch_.pitch(), pitch_var, toe_var)) {
      ++counters_.toe_line_refused;
      return false;
    }
    if (slope_.applies()) {
      ++counters_.slope_updates;
      pitch_.toeLineFix(toe_line - slope_.slope(), toe_var + slope_.variance());
      ++counters_.toe_line_fixes;
      return true;
    }
  }
  pitch_.toeLineFix(toe_line);
  ++counters_.toe_line_fixes;
  return true;
}

}  // namespace biped
