#include "walking/walking_controller.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "control/phase.h"
#include "model/actuators.h"
#include "model/extended_dynamics.h"
#include "sensing/joint_map.h"

namespace biped {

WalkingController::WalkingController(const GaitParameters* library, int count, const SupervisorConfig& supervisor,
                                     int initial_index, Leg initial_stance, TouchdownSettings touchdown,
                                     const EstimationSettings& estimation)
    : library_(library),
      count_(count),
      active_(initial_index),
      tracker_(initial_stance, touchdown),
      estimator_(estimation),
      supervisor_(library, count, supervisor) {
  restart(initial_index, initial_stance);
}

void WalkingController::restart(int initial_index, Leg stance) {
  active_ = initial_index;
  gait_ = library_[active_];
  regulator_.reset();
  last_step_speed_ = 0.0;
  tracker_.setStance(stance);
  supervisor_.reset(initial_index);
  started_ = false;
  had_tick_ = false;
  have_pre_impact_ = false;
}

Vec2<double> WalkingController::swingToeVelocity(const Tick& t) {
  return pointJacobian<double>(pinned::kSwingToe, LinkTrig<double>(t.q, t.qd)) * t.qd;
}

void WalkingController::applyImpactToVelocities(Tick& t, const Vec7<double>& q_pre, const Vec7<double>& qd_pre) {
  // The impact is rigid and inelastic in the model: the swing toe stops, the rest follows from
  // the momentum balance. The payload is the active controller's (the estimate's neighbour); the
  // gyro already measures the torso's new rate, so only the joints take the map's values.
  const ImpactResult<double> r = impactMap<double>(q_pre, qd_pre, gait_.nominal_payload_kg);
  double velocity[kNumPhysicalJoints];
  for (int c = 0; c < kNumActuated; ++c) velocity[physicalIndex(c, tracker_.stance())] = r.qd_post[c];
  for (double v : velocity)
    if (!std::isfinite(v)) return;
  estimator_.setJointVelocities(velocity);
  for (int j = 0; j < kNumPhysicalJoints; ++j) t.estimated.joint_velocity[j] = velocity[j];
}

void WalkingController::noteStepWalked(const Vec7<double>& q_pre, double time_s) {
  // The step length: the swing toe ahead of the stance toe at touchdown (before relabelling).
  const double length = pointPosition<double>(pinned::kSwingToe, LinkTrig<double>(q_pre, Vec7<double>::Zero())).x();
  const double duration = time_s - step_start_time_;
  step_start_time_ = time_s;
  // The first touchdown ends a step the firmware did not see start.
  if (steps_ < 2 || !(duration > 0.0)) return;
  last_step_speed_ = length / duration;
  if (speed_library_) regulator_.onStep(last_step_speed_);
}

WalkingController::Tick WalkingController::tick(const SensedState& sensed, double torque_scale) {
  Tick t{};
  t.estimated = started_ ? estimator_.update(sensed) : estimator_.reset(sensed, tracker_.stance());
  const bool estimated = estimator_.estimatingPitch();
  tracker_.toModel(t.estimated, t.q, t.qd);
  // The swing foot's switch closing: the toes are level between this state and the one before
  // (the impact fell between them), which is where the toe line is exact; by the time touchdown
  // is confirmed the old stance toe has already lifted.
  const bool swing_closed = t.estimated.foot_contact[otherLeg(tracker_.stance())];
  if (started_ && swing_closed && !swing_was_closed_) {
    estimator_.noteSwingContact(previous_q_, t.q);
    pre_impact_q_ = previous_q_;
    pre_impact_qd_ = previous_qd_;
    have_pre_impact_ = true;
  }
  if (!swing_closed) have_pre_impact_ = false;  // a scuff that opened again is no impact
  swing_was_closed_ = swing_closed;
  const double phase = normalizedPhase(gait_, stanceLegAngle<double>(t.q));
  // The impact seen in the encoders (TouchdownSettings::estimated_impact_jump_mps): only when
  // estimating, so the exact-state walks of the paper's figures do no extra work.
  const bool watch_impact = estimated && estimator_.settings().impact_map_velocities;
  const Vec2<double> swing_toe_velocity = watch_impact ? swingToeVelocity(t) : Vec2<double>::Zero();
  const bool impact_seen =
      started_ && had_tick_ && watch_impact &&
      (swing_toe_velocity - previous_swing_toe_velocity_).norm() > tracker_.settings().estimated_impact_jump_mps;
  t.touchdown = started_ && tracker_.detectTouchdown(t.estimated, t.q, phase, estimated, impact_seen);
  previous_swing_toe_velocity_ = swing_toe_velocity;
  if (t.touchdown) {
    ++steps_;
    if (robot_ && robot_->imu_offset_known && estimated && !robot_mismatch_ && steps_ >= kRobotMismatchAfterSteps &&
        std::abs(estimator_.pitchFilter().mountingOffset() - robot_->imu_offset_rad) > kRobotMismatchOffset_rad) {
      robot_mismatch_ = true;
      supervisor_.setEstimateBias(0.0);
    }
    const Vec7<double> q_pre = have_pre_impact_ ? pre_impact_q_ : t.q;
    const Vec7<double> qd_pre = have_pre_impact_ ? pre_impact_qd_ : previous_qd_;
    have_pre_impact_ = false;
    noteStepWalked(q_pre, sensed.time_s);
    if (estimator_.touchdownFix(t.q) && estimated) {
      t.estimated.torso_pitch = estimator_.pitchFilter().pitch();
      t.estimated.torso_pitch_rate = estimator_.pitchFilter().pitchRate();
    }
    if (estimator_.velocitiesFiltered() && estimator_.settings().impact_map_velocities)
      applyImpactToVelocities(t, q_pre, qd_pre);
    tracker_.toModel(t.estimated, t.q, t.qd);  // relabelled
    if (watch_impact) previous_swing_toe_velocity_ = swingToeVelocity(t);
    swing_was_closed_ = t.estimated.foot_contact[otherLeg(tracker_.stance())];
  }
  previous_q_ = t.q;
  previous_qd_ = t.qd;
  // Sensor time travels as integer microseconds (robot_state_t.utime): quantize the tick the same
  // way in-process, so `walk` and the LCM harness see identical tick lengths. A gap that is not a
  // plausible tick (negative, non-finite, a second or more) gives dt = 0: the estimators skip it
  // (found by fuzzing: huge timestamps overflowed an integer difference).
  const double gap = sensed.time_s - last_time_;
  const double dt = started_ && std::isfinite(gap) && gap > 0.0 && gap < 1.0 ? std::round(gap * 1e6) * 1e-6 : 0.0;
  if (!started_) step_start_time_ = sensed.time_s;
  if (!started_ || t.touchdown) {
    supervisor_.setMeasurementFilter(estimator_.velocitiesFiltered() ? &estimator_.lowPass() : nullptr);
    supervisor_.setActuatorFit(estimator_.estimatingPitch() && supervisor_.config().fit_friction_when_estimating);
    active_ = supervisor_.onStepStart();
    if (speed_library_) {
      const SpeedLibrary& lib = *speed_library_;
      gait_speed_ = regulator_.startStep(speed_command_, lib.minSpeed(), lib.maxSpeed());
      step_command_ = regulator_.command();
      interpolateGait(*speed_library_, gait_speed_, active_, gait_);
      supervisor_.setStepDuration(gait_.step_duration_s);  // the window follows the step's length
    } else {
      gait_ = library_[active_];
    }
  }
  started_ = true;
  last_time_ = sensed.time_s;
  const LinkTrig<double> trig(t.q, t.qd);
  const DynamicsTerms<double> terms = robot_ ? computeDynamicsTerms<double>(trig, robot_->forStance(tracker_.stance()))
                                             : computeDynamicsTerms<double>(trig);
  // Motor-side encoders: the control law damps on the motors' rates (collocated damping).
  const double* motor = estimator_.motorVelocities();
  Vec6<double> motor_rate = Vec6<double>::Zero();
  if (motor)
    for (int c = 0; c < kNumActuated; ++c) motor_rate[c] = motor[physicalIndex(c, tracker_.stance())];
  t.control = hzdControl(gait_, t.q, t.qd, terms, motor ? &motor_rate : nullptr,
                         estimator_.settings().motor_damping_bound_fraction);
  if (torque_scale < 1.0) t.control.u *= std::isfinite(torque_scale) && torque_scale > 0.0 ? torque_scale : 0.0;
  // The estimators predict with the joint torque: the motor command less the friction it compensates.
  // With filtered joint velocities, the pitch rate the estimators compare is delayed alike.
  Vec7<double> qd_seen = t.qd;
  if (estimator_.velocitiesFiltered()) qd_seen[kTorsoPitch] = estimator_.lowPassedPitchRate();
  // Compliant gears: the rigid model's momentum M qd holds the rotors at their joints' rates. With
  // motor encoders the estimators see the velocity of the true momentum, the links' plus each
  // rotor's J at its own rate: qd + M^-1 J (w_m - qd_a), so the rotor-on-spring mode's exchange
  // of momentum between rotor and link is not read as an acceleration the payload would explain.
  if (motor) {
    Vec7<double> rotor_momentum = Vec7<double>::Zero();
    rotor_momentum.head<kNumActuated>() = reflectedRotorInertia().cwiseProduct(motor_rate - t.qd.head<kNumActuated>());
    qd_seen += terms.M(gait_.nominal_payload_kg).llt().solve(rotor_momentum);
  }
  const Vec6<double> joint_torque = t.control.u - t.control.friction;
  const bool fresh_start = !had_tick_;
  for (int i = kTorqueHistory - 1; i > 0; --i) applied_[i] = fresh_start ? joint_torque : applied_[i - 1];
  applied_[0] = joint_torque;
  had_tick_ = true;
  int latency = estimator_.estimatingPitch() ? estimator_.settings().sensor_latency_ticks : 0;
  latency = latency < 0 ? 0 : (latency >= kTorqueHistory ? kTorqueHistory - 1 : latency);
  supervisor_.update(terms, qd_seen, applied_[latency], dt);
  t.command = tracker_.toPhysical(t.control.u);
  t.active_index = active_;
  t.gait_speed_mps = gait_speed_;
  t.step = steps_;
  return t;
}

}  // namespace biped
