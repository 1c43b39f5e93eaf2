#include "control/stance_tracker.h"

#include "model/planar_kinematics.h"

namespace biped {

int physicalIndex(int model_coord, Leg stance) {
  const bool left_stance = stance == kLeftLeg;
  switch (model_coord) {
    case kStanceHip: return left_stance ? kLeftHipJoint : kRightHipJoint;
    case kStanceKnee: return left_stance ? kLeftKneeJoint : kRightKneeJoint;
    case kSwingHip: return left_stance ? kRightHipJoint : kLeftHipJoint;
    case kSwingKnee: return left_stance ? kRightKneeJoint : kLeftKneeJoint;
    case kShoulder: return kShoulderJoint;
    default: return kElbowJoint;
  }
}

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

bool StanceTracker::detectTouchdown(const SensedState& s, const Vec7<double>& q, double phase) {
  if (phase < settings_.min_phase) return false;
  const LinkTrig<double> t(q, Vec7<double>::Zero());
  const Vec2<double> swing_toe = pointPosition<double>(pinned::kSwingToe, t);
  const bool ahead = swing_toe[0] > 0.0;
  const bool low = swing_toe[1] <= settings_.height_threshold_m;
  const bool switch_closed = settings_.use_contact_switch && s.foot_contact[otherLeg(stance_)];
  if (ahead && (low || switch_closed)) {
    stance_ = otherLeg(stance_);
    return true;
  }
  return false;
}

}  // namespace biped
