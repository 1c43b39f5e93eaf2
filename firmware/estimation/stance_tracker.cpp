#include "estimation/stance_tracker.h"

#include "model/planar_kinematics.h"

namespace biped {

void StanceTracker::toModel(const SensedState& s, Vec7<double>& q, Vec7<double>& qd) const {
  for (int c = 0; c < kNumActuated; ++c) {
    const int p = physicalIndex(c, stance_);
    q[c] = s.joint_position[p];
    qd[c] = s.joint_velocity[p];
  }
  q[kTorsoPitch] = s.torso_pitch;
  qd[kTorsoPitch] = s.torso_pitch_rate;
}

MotorCommand StanceTracker::toPhysical(const Vec6<double>& u_model) const {
  MotorCommand m;
  for (int c = 0; c < kNumActuated; ++c) m.torque[physicalIndex(c, stance_)] = u_model[c];
  return m;
}

bool StanceTracker::detectTouchdown(const SensedState& s, const Vec7<double>& q, double phase, bool estimated,
                                    bool impact_seen) {
  const bool switch_closed = settings_.use_contact_switch && s.foot_contact[otherLeg(stance_)];
  closed_states_ = switch_closed ? closed_states_ + 1 : 0;
  if (phase < settings_.min_phase) return false;
  const LinkTrig<double> t(q, Vec7<double>::Zero());
  const Vec2<double> swing_toe = pointPosition<double>(pinned::kSwingToe, t);
  const bool ahead = swing_toe[0] > 0.0;
  bool down;
  if (!estimated) {
    down = swing_toe[1] <= settings_.height_threshold_m || switch_closed;
  } else {
    const bool debounced = closed_states_ >= settings_.estimated_debounce_states;
    down = ((debounced || impact_seen) && swing_toe[1] <= settings_.estimated_switch_max_height_m) ||
           swing_toe[1] <= settings_.estimated_height_threshold_m;
  }
  if (ahead && down) {
    setStance(otherLeg(stance_));
    return true;
  }
  return false;
}

}  // namespace biped
